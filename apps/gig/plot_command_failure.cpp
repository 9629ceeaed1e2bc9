#include "plot_command_failure.h"

#include <exception>
#include <iostream>

#include "commands.h"
#include "gig/output_folder.h"
#include "plot/gnuplot.h"
#include "plot/render.h"
#include "plot/run_data.h"
#include "plot/sweep_figures.h"

namespace gig::app {

int ExitForCurrentPlotException(const std::string& command) {
  const auto say = [&](const std::exception& e) { std::cerr << command << ": error: " << e.what() << "\n"; };
  try {
    throw;
  } catch (const plot::RunFileError& e) {
    say(e);
    return kExitBadInput;
  } catch (const plot::FigureNameError& e) {
    say(e);
    return kExitBadInput;
  } catch (const plot::SweepSelectionError& e) {
    say(e);
    return kExitBadInput;
  } catch (const plot::NothingToPlotError& e) {
    say(e);
    return kExitBadInput;
  } catch (const OutputError& e) {
    say(e);
    return kExitBadInput;
  } catch (const std::exception& e) {  // plot::PlotError included
    say(e);
    return kExitError;
  }
}

}  // namespace gig::app
