#include "report_learning.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "report_python.h"

namespace docksim::cli {

namespace {

namespace fs = std::filesystem;

bool is_seed_dir(const fs::path& p) { return p.filename().string().rfind("seed_", 0) == 0; }

// dir/train_log.csv, then dir/seed_*/train_log.csv in name order.
std::vector<std::string> own_logs(const fs::path& dir) {
  std::vector<std::string> logs, seeds;
  std::error_code ec;
  if (fs::is_regular_file(dir / "train_log.csv", ec)) logs.push_back((dir / "train_log.csv").string());
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && is_seed_dir(e.path()) && fs::is_regular_file(e.path() / "train_log.csv", ec))
      seeds.push_back((e.path() / "train_log.csv").string());
  std::sort(seeds.begin(), seeds.end());
  logs.insert(logs.end(), seeds.begin(), seeds.end());
  return logs;
}

void collect(const fs::path& root, const fs::path& dir, int depth, std::vector<LearningGroup>& out) {
  std::vector<fs::path> subdirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && !is_seed_dir(e.path())) subdirs.push_back(e.path());
  std::sort(subdirs.begin(), subdirs.end());
  for (const auto& sub : subdirs) {
    std::vector<std::string> logs = own_logs(sub);
    if (!logs.empty() && logs.front() != (sub / "train_log.csv").string())
      out.push_back({sub.string(), fs::relative(sub, root).string(), std::move(logs)});
    else if (depth < 3)
      collect(root, sub, depth + 1, out);
  }
}

std::string figure_name(const std::string& label) {
  std::string name = "learning_curves";
  if (!label.empty()) name += "_" + label;
  std::replace(name.begin(), name.end(), '/', '_');
  return "figures/" + name + ".png";
}

}  // namespace

std::vector<LearningGroup> find_learning_groups(const std::string& dir) {
  std::vector<std::string> logs = own_logs(dir);
  if (!logs.empty()) return {{dir, "", std::move(logs)}};
  std::vector<LearningGroup> groups;
  collect(dir, dir, 1, groups);
  return groups;
}

LearningCurves draw_learning_curves(const std::vector<LearningGroup>& groups, const std::string& figures_dir) {
  LearningCurves lc;
  for (const auto& g : groups) {
    const std::string figure = figure_name(g.label);
    std::vector<std::string> args = {"--out", (fs::path(figures_dir).parent_path() / figure).string()};
    if (!g.label.empty()) args.insert(args.end(), {"--title", g.label});
    for (const auto& log : g.logs) {
      const std::string label = fs::relative(fs::path(log).parent_path(), g.dir).string();
      args.insert(args.end(), {"--label", label == "." ? "run" : label, log});
    }
    try {
      lc.tables.push_back(run_plot_script("plot_learning_curves.py", args));
      lc.figures.push_back(figure);
    } catch (const std::runtime_error& e) {
      lc.error = std::string("learning curves failed: ") + e.what();
      lc.figures.clear();
      lc.tables.clear();
      return lc;
    }
  }
  return lc;
}

void write_learning_section(std::ostream& md, const std::vector<LearningGroup>& groups, const LearningCurves& lc) {
  if (!lc.error.empty()) {
    md << "The learning curves could not be drawn: `" << lc.error << "`\n\n";
    return;
  }
  md << "Episode return and success rate against environment steps, smoothed over a window of "
        "episodes; with several seeds the line is the mean over seeds and the band its 95 % "
        "confidence interval (percentile bootstrap over seeds, 10 000 resamples, seed 0; with 3 "
        "seeds it is about the seeds' range).\n\n";
  for (std::size_t i = 0; i < lc.figures.size(); ++i) {
    if (!groups[i].label.empty()) md << "### " << groups[i].label << "\n\n";
    md << "![Episode return and success rate vs environment steps](" << lc.figures[i] << ")\n\n"
       << lc.tables[i] << "\n";
  }
}

}  // namespace docksim::cli
