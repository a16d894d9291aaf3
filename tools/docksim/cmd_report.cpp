// docksim report — a Markdown report of a run directory (opens on GitHub: relative links):
// results table from summary.json, the overview trajectory figure, learning curves (when the
// run has training logs, or per directory of seed_* runs below it: report_learning.h; drawn by
// tools/plot_learning_curves.py), time series of the episodes
// (report_timeseries.h; drawn by tools/plot_timeseries.py), per-episode snapshots.
//   OUT/report.md, OUT/figures/{overview,episode_NNN,learning_curves,timeseries_*}.png,
//   OUT/figures/timeseries{,_stats}.csv
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "docksim/output_dir.h"
#include "docksim/scene_builder.h"
#include "docksim/agents/episode_json.h"
#include "report_learning.h"
#include "report_timeseries.h"

namespace docksim::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ReportOptions {
  std::string run;
  std::string out;
  std::string scenario;
  int max_snapshots = 60;
  bool force = false;
};

// ---- summary.json access: missing or null values print as "n/a" ----

std::optional<double> number(const json& j, const char* key) {  // older names too (agents::field_of)
  const json* v = agents::field_of(j, key);
  if (!v || !v->is_number()) return std::nullopt;
  return v->get<double>();
}

std::string text(const json& j, const char* key, const std::string& fallback = "n/a") {
  if (!j.is_object() || !j.contains(key)) return fallback;
  if (j[key].is_string()) return j[key].get<std::string>();
  if (j[key].is_null()) return fallback;
  return j[key].dump();
}

std::string fixed(std::optional<double> x, int digits) {
  return x && std::isfinite(*x) ? fmt::format("{:.{}f}", *x, digits) : "n/a";
}

json read_summary(const std::string& dir) {
  const fs::path path = fs::path(dir) / "summary.json";
  std::ifstream in(path);
  if (!in)
    throw LoadError({path.string(), 0, 0}, "",
                    "cannot open file (a report needs the summary.json that `docksim run` writes)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw LoadError({path.string(), 0, 0}, "", std::string("not valid JSON: ") + e.what());
  }
}

void write_results(std::ostream& md, const json& s) {
  const auto episodes = number(s, "episodes"), docked = number(s, "docked");
  md << "## Results\n\n| metric | value |\n|---|---|\n";
  md << fmt::format("| success rate | {} of {} episodes docked ({}%) |\n", fixed(docked, 0),
                    fixed(episodes, 0),
                    fixed(number(s, "success_rate") ? std::optional(100 * *number(s, "success_rate"))
                                                    : std::nullopt,
                          1));
  md << fmt::format("| steps to goal (docked episodes) | {} steps ({} s) |\n",
                    fixed(number(s, "mean_steps_to_goal"), 1), fixed(number(s, "mean_time_to_goal_s"), 1));
  md << fmt::format("| return (mean ± std) | {} ± {} |\n", fixed(number(s, "mean_return"), 1),
                    fixed(number(s, "std_return"), 1));
  md << fmt::format("| contact onsets | {} in total, {} per episode: outside {}, mouth {}, cone {}, bore {}, map {} |\n",
                    fixed(number(s, "total_contacts"), 0), fixed(number(s, "mean_contacts"), 2),
                    fixed(number(s, "mean_contacts_outside"), 2), fixed(number(s, "mean_contacts_mouth"), 2),
                    fixed(number(s, "mean_contacts_cone"), 2), fixed(number(s, "mean_contacts_bore"), 2),
                    fixed(number(s, "mean_contacts_map"), 2));
  md << fmt::format("| time in contact | {} s per episode |\n", fixed(number(s, "mean_contact_time_s"), 2));
  md << fmt::format("| largest contact impulse (one substep) | {} N s (mean of each episode's largest {} N s) |\n",
                    fixed(number(s, "max_impulse_Ns"), 2), fixed(number(s, "mean_max_impulse_Ns"), 2));
  md << fmt::format("| speed at first contact | {} m/s |\n", fixed(number(s, "mean_first_contact_speed_mps"), 2));
  md << fmt::format("| arrival speed (docked episodes) | {} m/s |\n", fixed(number(s, "mean_arrival_speed_mps"), 2));
  md << fmt::format("| thrust impulse (Σ\\|thrust\\| dt) | {} N s per episode |\n",
                    fixed(number(s, "mean_thrust_impulse_Ns"), 1));
  md << fmt::format("| thrust energy (work through the water) | {} J per episode |\n\n",
                    fixed(number(s, "mean_thrust_energy_J"), 1));
  const json* records = agents::records_of(s);
  if (!records) return;
  md << "| episode | reason | steps | time [s] | return | contacts (outside / inside) | time in contact [s] | largest "
        "impulse [N s] | nose at the end (x, y) [m] | thrust impulse [N s] | thrust energy [J] |\n"
        "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& e : *records) {
    std::optional<double> inside;
    if (number(e, "contacts_mouth") && number(e, "contacts_cone") && number(e, "contacts_bore"))
      inside = *number(e, "contacts_mouth") + *number(e, "contacts_cone") + *number(e, "contacts_bore");
    std::string nose = "-";
    if (e.contains("final_nose_m") && e["final_nose_m"].is_array() && e["final_nose_m"].size() == 3 &&
        e["final_nose_m"][0].is_number() && e["final_nose_m"][1].is_number())
      nose = fmt::format("{:.2f}, {:.2f}", e["final_nose_m"][0].get<double>(), e["final_nose_m"][1].get<double>());
    md << fmt::format("| {} | {} | {} | {} | {} | {} ({} / {}) | {} | {} | {} | {} | {} |\n", text(e, "episode"),
                      text(e, "reason"), fixed(number(e, "steps"), 0), fixed(number(e, "time_s"), 1),
                      fixed(number(e, "return"), 1), fixed(number(e, "contacts"), 0),
                      fixed(number(e, "contacts_outside"), 0), fixed(inside, 0), fixed(number(e, "contact_time_s"), 2),
                      fixed(number(e, "max_impulse_Ns"), 2), nose, fixed(number(e, "thrust_impulse_Ns"), 1),
                      fixed(number(e, "thrust_energy_J"), 1));
  }
  md << "\n";
}

// Rows of three pictures, each with its caption as the table header.
void write_snapshot_grid(std::ostream& md, const std::vector<TrajectoryData>& trajs,
                         const ScenarioDef& scenario, const json& summary, std::size_t shown) {
  std::map<int, std::string> reason;
  if (const json* records = agents::records_of(summary))
    for (const auto& e : *records)
      if (number(e, "episode")) reason[int(*number(e, "episode"))] = text(e, "reason", "");
  for (std::size_t row = 0; row < shown; row += 3) {
    std::string head = "|", rule = "|", pics = "|";
    for (std::size_t i = row; i < std::min(row + 3, shown); ++i) {
      const int n = trajs[i].episode >= 0 ? trajs[i].episode : int(i);
      const bool ok = trajectory_docked(trajs[i], scenario);
      std::string why = reason.count(n) ? reason[n] : "";
      head += fmt::format(" episode {}: {} |", n, ok ? "docked" : why.empty() ? "not docked" : why);
      rule += ":---:|";
      pics += fmt::format(" ![episode {}](figures/episode_{:03d}.png) |", n, n);
    }
    md << head << "\n" << rule << "\n" << pics << "\n\n";
  }
}

// Top view framed on the station and the docking region (1 m around them): the final approach
// and the goal tolerance, which the overview shows too small to read.
void write_closeup(const ScenarioDef& scenario, const std::vector<TrajectoryData>& trajs,
                   const std::string& path) {
  FigureOptions fo;
  fo.vehicle = false;
  fo.zones_on_top = true;
  fo.marker_px = 5.f;
  const Figure fig = build_figure(scenario, trajs, fo);
  CameraDef cam = figure_camera(fig, CameraDef::Kind::kTop, 1280, 720);
  cam.view_bounds_W = docking_view_bounds(fig);
  write_png(render(fig.scene, cam), path);
}

// The scenario a directory names: summary.json (run), else config.json (train) in it or in its
// first seed_*/ directory, else "".
std::string scenario_of(const std::string& dir, const std::optional<RunListing>& run,
                        const std::vector<std::string>& logs) {
  if (run && !run->scenario_file.empty()) return run->scenario_file;
  std::vector<fs::path> configs = {fs::path(dir) / "config.json"};
  for (const auto& log : logs) configs.push_back(fs::path(log).parent_path() / "config.json");
  for (const auto& path : configs) {
    std::ifstream in(path);
    if (!in) continue;
    const json j = json::parse(in, nullptr, false);
    if (j.is_object() && j.contains("scenario") && j["scenario"].is_object() &&
        !text(j["scenario"], "file", "").empty())
      return text(j["scenario"], "file", "");
  }
  return "";
}

// eval.md (from `docksim eval`) embedded with its headings moved below ours.
void write_evaluation(std::ostream& md, const std::string& dir) {
  std::ifstream in(fs::path(dir) / "eval.md");
  if (!in) return;
  md << "## Evaluation (`eval.md`)\n\n";
  for (std::string line; std::getline(in, line);) md << (line.rfind('#', 0) == 0 ? "##" : "") << line << "\n";
  md << "\n";
}

void write_trajectory_section(std::ostream& md) {
  md << "## Trajectories\n\n![All episodes, top view](figures/overview.png)\n\n"
     << "Top view, north up, east right, scale bar bottom left. Each line is the path of the "
        "vehicle's nose in one episode (one colour per episode): a disc marks the start, a square "
        "the end, green if it docked and red if it did not. The translucent green triangle is the "
        "docking region in front of the station; the brighter patch at its apex is the goal "
        "tolerance (the success box inside the region). The light rectangle is the workspace the "
        "nose must stay in; an arrow shows the current when there is one.\n\n"
     << "![Close-up of the station and the docking region](figures/docking_closeup.png)\n\n"
     << "The same episodes close to the station: the docking region (green outline) and the goal "
        "tolerance (bright outline) where the nose has to end.\n\n";
}

int report_command(const ReportOptions& o) {
  if (o.max_snapshots < 0)
    throw std::invalid_argument(fmt::format("--max-snapshots must be >= 0 (got {})", o.max_snapshots));
  std::error_code ec;
  if (!fs::is_directory(o.run, ec)) throw LoadError({o.run, 0, 0}, "", "not a directory (expected a run directory)");
  // --out: a report directory of its own, refused when occupied unless --force, which replaces
  // it whole at the end (output_dir.h); without it (or naming the run directory) report.md and
  // figures/ go into the run directory.
  const fs::path run_abs = fs::weakly_canonical(fs::absolute(o.run), ec);
  const bool own_dir = !o.out.empty() && fs::weakly_canonical(fs::absolute(o.out), ec) != run_abs;
  if (own_dir) {
    const std::string rel = run_abs.lexically_relative(fs::weakly_canonical(fs::absolute(o.out), ec)).string();
    if (!rel.empty() && rel.rfind("..", 0) != 0)
      throw std::invalid_argument(fmt::format("--out {}: holds the run directory {}: choose another --out", o.out, o.run));
    check_output_dir(o.out, {}, o.force);
    check_can_create(o.out, "--out");
  } else {
    check_can_create((fs::path(o.run) / "report.md").string(), "");
  }
  // What the directory holds: episodes (run/eval), a summary, training logs.
  std::optional<RunListing> run;
  if (fs::is_directory(fs::path(o.run) / "episodes", ec)) run = list_run(o.run);
  const bool has_summary = fs::exists(fs::path(o.run) / "summary.json", ec);
  const json summary = has_summary ? read_summary(o.run) : json::object();
  const auto groups = find_learning_groups(o.run);
  std::vector<std::string> logs;
  for (const auto& g : groups) logs.insert(logs.end(), g.logs.begin(), g.logs.end());
  if (!run && !has_summary && logs.empty())
    throw LoadError({o.run, 0, 0}, "",
                    "not a run directory (no episodes/episode_NNN.csv, summary.json or train_log.csv; "
                    "expected the output of `docksim run`, `train` or `eval`)");
  const std::string scenario_file = o.scenario.empty() ? scenario_of(o.run, run, logs) : o.scenario;
  if (run && scenario_file.empty())
    throw std::invalid_argument("report: no scenario for the episodes in " + o.run +
                                " (no summary.json or config.json names one): give --scenario FILE");
  std::optional<ScenarioDef> scenario;
  if (!scenario_file.empty()) scenario = load_scenario(scenario_file);
  const std::vector<TrajectoryData> trajs = run ? read_run(*run, *scenario) : std::vector<TrajectoryData>{};
  const TimeSeries series = run ? read_time_series(*run, *scenario) : TimeSeries{};
  std::optional<StagedDir> staged;
  if (own_dir) staged.emplace(o.out);
  const std::string out = staged ? staged->path() : o.run;
  const fs::path figures = fs::path(out) / "figures";
  fs::create_directories(figures);

  SnapshotOptions so;
  so.max_episodes = std::size_t(o.max_snapshots);
  const std::size_t shown = std::min(trajs.size(), so.max_episodes);
  if (run) {
    write_snapshots(*scenario, trajs, figures.string(), so);
    write_closeup(*scenario, trajs, (figures / "docking_closeup.png").string());
  }
  const LearningCurves curves = draw_learning_curves(groups, figures.string());
  const std::string curves_error = curves.error;

  AtomicFile file((fs::path(out) / "report.md").string());
  std::ostream& md = file.out();
  md << "# docksim report: " << (scenario ? scenario->name : fs::path(o.run).filename().string())
     << "\n\n| | |\n|---|---|\n";
  md << "| run directory | `" << fs::absolute(o.run).lexically_normal().string() << "` |\n";
  if (scenario)
    md << "| scenario | `" << scenario->file << "` (" << to_string(scenario->sim.mode) << "): "
       << scenario->description << " |\n";
  if (has_summary)
    md << "| controller | " << text(summary, "controller") << " |\n| seed | " << text(summary, "seed") << " |\n";
  if (run) md << "| episodes | " << trajs.size() << " |\n";
  md << "\n";
  if (has_summary)
    write_results(md, summary);
  else
    md << "## Results\n\nNo `summary.json` in this directory (it comes from `docksim run`).\n\n";
  write_evaluation(md, o.run);

  std::string series_error;
  int series_figures = 0;
  if (run) {
    write_trajectory_section(md);
    series_figures = write_time_series_section(md, series, figures.string(), &series_error);
  } else
    md << "## Trajectories\n\nNo episode trajectories in this directory (`episodes/episode_NNN.csv`, "
          "written by `docksim run --out DIR`).\n\n";

  md << "## Learning curves\n\n";
  if (logs.empty()) {
    md << "No training log in this run directory (`train_log.csv` or `seed_*/train_log.csv`)";
    if (has_summary) md << ": these episodes were run by the `" << text(summary, "controller") << "` controller";
    md << ", so there are no learning curves.\n\n";
  } else {
    write_learning_section(md, groups, curves);
  }

  if (run) {
    md << "## Per-episode snapshots\n\n";
    if (shown < trajs.size())
      md << "The first " << shown << " of " << trajs.size() << " episodes (`--max-snapshots`).\n\n";
    write_snapshot_grid(md, trajs, *scenario, summary, shown);
  }
  file.commit();
  if (staged) staged->commit();

  const std::string abs = fs::absolute(own_dir ? o.out : o.run).lexically_normal().string();
  std::printf("wrote %s/report.md and %zu figures in %s/figures/\n", abs.c_str(),
              (run ? shown + 2 : 0) + series_figures + curves.figures.size(), abs.c_str());
  for (const std::string* error : std::initializer_list<const std::string*>{&curves_error, &series_error})
    if (!error->empty()) std::fprintf(stderr, "error: %s\n", error->c_str());
  if (!curves_error.empty() || !series_error.empty()) return 1;
  return 0;
}

}  // namespace

Action add_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  app.add_option("run", o->run, "Run directory: episodes from run/eval, train logs from train (either or both), or a "
                 "parent of seed_* training directories (a sweep's output)")
      ->required();
  app.add_option("--out", o->out, "Report directory (default: the run directory)");
  app.add_flag("--force", o->force, "Replace --out whole if it exists and is not empty (a docksim output directory only)");
  app.add_option("--scenario", o->scenario, "Scenario file (default: the one summary.json or config.json names)");
  app.add_option("--max-snapshots", o->max_snapshots, "Per-episode pictures at most")->capture_default_str();
  return [o] { return report_command(*o); };
}

}  // namespace docksim::cli
