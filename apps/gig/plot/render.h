// Drawing figures: builds the scripts, runs gnuplot once into a staging
// folder, labels the SVGs. Nothing reaches the destination until every
// figure is drawn (see Staging).
#pragma once

#include <string>
#include <vector>

#include "figure.h"
#include "gnuplot.h"

namespace gig::plot {

// A figure name that is none of FigureNames(), or a choice that draws nothing.
class FigureNameError : public PlotError {
 public:
  using PlotError::PlotError;
};

// The figures `gig plot` knows, in their drawing order.
const std::vector<std::string>& FigureNames();

// Scripts for the figures named (all when empty). `resilience` stands for
// one figure per event (resilience-<FileStem of the event's name>);
// `connectivity`, the name of `value` before run.json version 3, stands for
// `value`. Every figure gets its own name, also as a file name on a
// case-insensitive file system. The figures of robots (configuration,
// network, animation) are skipped for a run whose model has none, each with
// a one-line note added to `notes`. Throws FigureNameError for an unknown
// name or when nothing is left to draw.
std::vector<FigureScript> BuildFigures(const RunData& run, const std::vector<std::string>& names,
                                       const FigureOptions& opt, std::vector<std::string>* notes = nullptr);

struct DrawnFigure {
  std::string name, title;
  std::vector<std::string> files;  // file names inside the folder drawn into
};

// Draws into `folder` (which exists): NAME.svg and (with opt.png) NAME.png, or NAME.gif for
// the animation. Throws PlotError.
std::vector<DrawnFigure> DrawFigures(const std::vector<FigureScript>& figures, const std::string& folder,
                                     const FigureOptions& opt);

// A temporary folder next to a destination, ".<name>.tmp-<pid>[-n]";
// removed when done with, and by RemoveStagingFolders when the process is
// ended by a signal. Those of a process that no longer exists (killed
// harder) are removed by the next Staging for the same destination.
class Staging {
 public:
  // For a destination path (folder or file): a fresh hidden sibling folder.
  // Throws PlotError with the system's reason when it cannot be made.
  explicit Staging(const std::string& destination);
  ~Staging();
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  const std::string& path() const { return path_; }
  // Moves `files` (names inside the staging folder) into `folder`, creating
  // it when missing; each file replaces any old one by a rename.
  void CommitInto(const std::vector<std::string>& files, const std::string& folder);
  // Moves one staged file to `destination`.
  void CommitAs(const std::string& file, const std::string& destination);

 private:
  std::string path_;
};

// Removes every staging folder of this process still there (for the signal
// thread: takes a lock, throws nothing).
void RemoveStagingFolders();

}  // namespace gig::plot
