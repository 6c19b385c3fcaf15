// `hector suite`: every scenario under a folder (fixtures/ excluded), run one after another
// (a load scenario of the humanoid twice: as written and as NAME_estimated, on the online
// payload estimate; SuiteVariants), summarized as a table (scenario, pass, key metrics) on stdout, in suite.md and suite.json.
// A trial set (trials.h) is one row, "k/n trials passed" with the failed values, passed when
// its pass fraction is met; suite.json carries its per-trial results.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <optional>

#include "hector/scenario/runner.h"
#include "hector/scenario/trials.h"

namespace hector::scenario {

struct SuiteOptions {
  std::string scenario_dir;             // default: the repository's scenarios/
  std::string out_dir = "out/suite";    // one subfolder per scenario
  std::vector<std::string> overrides;   // applied to every scenario (--set)
  std::vector<std::string> only;        // run only these scenario names (empty: all)
  bool plots = true;
  /// Each run's observer (RunOptions::make_observer: `hector suite --video`); empty: none.
  std::function<std::unique_ptr<RunObserver>(const ClosedLoop&, const std::string&)>
      make_observer;
};

struct SuiteEntry {
  std::string file;
  std::string name;
  bool passed = false;
  std::string error;   // setup error (bad file), empty otherwise
  RunResult result;    // a single run (default for a trial set)
  std::optional<TrialSetResult> trials;  // a trial set: its trials (passed: the set passed)
};

/// One run of a scenario file in the suite: the row's name suffix and the overrides added to
/// the suite's own.
struct SuiteVariant {
  std::string suffix;                   // appended to the scenario name ("" for the file as is)
  std::vector<std::string> overrides;   // key=value, applied after the suite's --set
};

/// Name suffix of the estimated-payload variant.
inline constexpr char kEstimatedSuffix[] = "_estimated";

/// The runs of one scenario file: the file as it is and, for a load scenario of the humanoid
/// (payloads[] entries, control.payload_source scenario), NAME_estimated with
/// control.payload_source=estimated (issue #15 item 5: each load scenario with both payload
/// sources; the scenario files stay as they are). A file that does not load: itself only.
std::vector<SuiteVariant> SuiteVariants(const std::string& file,
                                        const std::vector<std::string>& overrides);

/// Scenario files of the suite: *.yaml directly in dir, sorted, fixtures excluded.
std::vector<std::string> ListSuiteScenarios(const std::string& dir);

/// Runs the suite; progress goes to stdout. Writes out_dir/suite.md and suite.json.
std::vector<SuiteEntry> RunSuite(const SuiteOptions& options);

/// Markdown table of the results: one row per entry, a trial set as one row.
std::string SuiteMarkdown(const std::vector<SuiteEntry>& entries);

}  // namespace hector::scenario
