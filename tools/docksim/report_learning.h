// docksim report — learning curves of training directories (drawn by tools/plot_learning_curves.py:
// the mean over seeds with a 95 % percentile-bootstrap band).
//
// Which logs: the directory's own (RUN/train_log.csv, then RUN/seed_*/train_log.csv in name
// order) as one group; if it has none, every directory below it (up to 3 levels, in name order,
// not inside a seed_* directory) that holds seed_*/train_log.csv is a group of its own — a sweep's
// OUT/<scenario>/<algo>/ or results/<experiment>/<scenario>/<algo>/ — with one figure each.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace docksim::cli {

struct LearningGroup {
  std::string dir;                // the directory the logs are in or under
  std::string label;              // dir relative to the report's directory ("" for itself)
  std::vector<std::string> logs;  // train_log.csv files, one per seed
};

std::vector<LearningGroup> find_learning_groups(const std::string& dir);

struct LearningCurves {
  std::vector<std::string> figures;  // figures/learning_curves[_<label>].png, one per group
  std::vector<std::string> tables;   // the final-values table of each (Markdown)
  std::string error;                 // the first failure; then nothing is shown
};

// Draws each group's figure into figures_dir.
LearningCurves draw_learning_curves(const std::vector<LearningGroup>& groups, const std::string& figures_dir);

// The report's "Learning curves" section (the caller says why there are none, if none).
void write_learning_section(std::ostream& md, const std::vector<LearningGroup>& groups, const LearningCurves& lc);

}  // namespace docksim::cli
