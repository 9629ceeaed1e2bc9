// docs/config.md documents every key of a sweep file (its schema, compare's
// keys) and the columns summary.csv gains with pairing.
#include <gtest/gtest.h>

#include "paired_stats.h"
#include "sweep_file.h"
#include "sweep_pairing.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

TEST(SweepDoc, DocumentsEveryKeyOfTheSweepFile) {
  const std::string doc = ReadText(std::string(GIG_SOURCE_DIR) + "/docs/config.md");
  ASSERT_NE(doc.find("## Sweep files"), std::string::npos);
  const std::size_t section = doc.find("## Sweep files");
  const Schema schema = sweep::SweepSchema();
  for (const auto& spec : schema.specs()) {
    const bool own = doc.find("| `" + spec.key + "` |", section) != std::string::npos;
    EXPECT_TRUE(own) << "docs/config.md's sweep section has no row for '" << spec.key << "'";
    if (spec.element)
      for (const auto& sub : spec.element->specs())
        EXPECT_NE(doc.find("| `" + spec.key + "." + sub.key + "` |", section), std::string::npos)
            << "no row for '" << spec.key << "." << sub.key << "'";
  }
  // compare's map form, a key of type any, has its own rows.
  const Schema compare = sweep::CompareSchema();
  for (const auto& spec : compare.specs())
    EXPECT_NE(doc.find("| `compare." + spec.key + "` |", section), std::string::npos) << "no row for 'compare." << spec.key << "'";
  for (const auto& column : sweep::PairedColumns())
    EXPECT_NE(doc.find("`" + column + "`", section), std::string::npos) << "summary.csv column " << column;
  for (const auto& metric : sweep::RowMetrics())
    EXPECT_NE(doc.find("`" + metric + "`", section), std::string::npos) << metric;
}

}  // namespace
}  // namespace gig::testing
