#include "document_limits.h"

#include <algorithm>
#include <vector>

#include "gig/config.h"
#include "gig/error.h"
#include "gig/params.h"
#include "gig/text.h"

namespace gig::internal {

void CheckUtf8Text(std::string_view text, const std::string& file) {
  const std::size_t bad = FirstInvalidUtf8(text);
  if (bad == text.size()) return;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + bad, '\n'));
  throw ConfigError("", "the file is not valid UTF-8 (byte " + std::to_string(bad + 1) +
                            " of the file); configs are UTF-8 text",
                    line, file);
}

namespace {

class TreeWalker {
 public:
  TreeWalker(std::string base, const std::string& file) : base_(std::move(base)), file_(file) {}

  void Walk(const YAML::Node& node, int depth) {
    if (node.IsSequence() || node.IsMap())
      for (const YAML::Node& above : ancestors_)
        if (node.is(above))
          Fail("an alias refers to a node that contains it (a cycle); an alias must not nest "
               "into its own anchor",
               node);
    ancestors_.push_back(node);
    if (++nodes_ > kMaxConfigNodes)
      Fail("the document expands to more than " + std::to_string(kMaxConfigNodes) +
           " nodes (through aliases *name); write the values out or make them fewer");
    if (depth > kMaxConfigDepth)
      Fail("the document is nested deeper than " + std::to_string(kMaxConfigDepth) + " levels");
    switch (node.Type()) {
      case YAML::NodeType::Scalar: {
        const std::string& text = node.Scalar();
        bytes_ += text.size();
        if (bytes_ > kMaxConfigExpandedBytes)
          Fail("the document expands to more than " + std::to_string(kMaxConfigExpandedBytes) +
               " bytes of text (through aliases *name)");
        break;
      }
      case YAML::NodeType::Sequence:
        WalkItems(node, depth);
        break;
      case YAML::NodeType::Map:
        WalkEntries(node, depth);
        break;
      default:
        break;
    }
    ancestors_.pop_back();
  }

 private:
  void WalkItems(const YAML::Node& list, int depth) {
    std::size_t i = 0;
    for (const YAML::Node& item : list) {
      steps_.push_back("[" + std::to_string(i++) + "]");
      Walk(item, depth + 1);
      steps_.pop_back();
    }
  }

  void WalkEntries(const YAML::Node& map, int depth) {
    for (const auto& kv : map) {
      steps_.push_back(kv.first.IsScalar() ? Printable(kv.first.Scalar()) : "<key>");
      Walk(kv.first, depth + 1);
      Walk(kv.second, depth + 1);
      steps_.pop_back();
    }
  }

  [[noreturn]] void Fail(const std::string& message) { Fail(message, ancestors_.back()); }
  [[noreturn]] void Fail(const std::string& message, const YAML::Node& at) {
    std::string path = base_;
    for (const std::string& step : steps_) path = JoinPath(path, step);
    throw ConfigError(path, message, LineOf(at), file_);
  }

  const std::string base_;
  const std::string& file_;
  std::size_t nodes_ = 0;
  std::size_t bytes_ = 0;
  std::vector<std::string> steps_;
  std::vector<YAML::Node> ancestors_;
};

}  // namespace

void CheckDocumentTree(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (!node.IsDefined()) return;
  TreeWalker(path, file).Walk(node, 0);
}

}  // namespace gig::internal
