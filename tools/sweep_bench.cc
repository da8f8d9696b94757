#include "sweep_bench.h"

#include <sys/stat.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "draw_run.h"
#include "io/child_process.h"
#include "io/text_file.h"
#include "sweep/sweep_results.h"

namespace baxter {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double modificationTime(const fs::path& file) {
  struct stat status {};
  if (stat(file.c_str(), &status) != 0) return 0.0;
  return static_cast<double>(status.st_mtim.tv_sec) + status.st_mtim.tv_nsec * 1e-9;
}

// Runs the program and returns its wall time; throws with its log when it
// fails (exit status above 2: a bound missed still measured a run).
double timed(const std::vector<std::string>& argv, const fs::path& log) {
  ChildSpec spec;
  spec.argv = argv;
  spec.stdout_path = log.string();
  spec.stderr_path = "=stdout";
  const auto start = Clock::now();
  const ChildExit exit = runChild(spec);
  const double seconds = secondsSince(start);
  if (!exit.started || exit.signal != 0 || exit.exit_code > 2)
    throw std::runtime_error(argv[0] + " " + argv[1] + " failed (" + exit.describe() +
                             "): " + readTextFile(log.string(), "log").substr(0, 2000));
  return seconds;
}

}  // namespace

nlohmann::json measureSweeps(const std::string& program, const std::string& scenarios_dir, int runs,
                             const std::string& work_dir) {
  const fs::path work(work_dir);
  fs::remove_all(work);
  fs::create_directories(work);
  nlohmann::json figures;
  const std::string scenario = (fs::path(scenarios_dir) / "default.yaml").string();

  figures["single_run_wall_s"] =
      timed({program, "run", scenario, "--out", (work / "single").string(), "--quiet"}, work / "single.log");

  const fs::path sweep = work / "sweep.yaml";
  std::ofstream(sweep) << "name: bench\nscenarios: " << scenario << "\nseed: 1\ndraws: " << runs
                       << "\nrandom:\n  perturbations.gravity_model_mass_error: {uniform: [0.02, 0.06]}\n";
  const double local =
      timed({program, "sweep", sweep.string(), "--out", (work / "local").string(), "--jobs", "2"},
            work / "local.log");
  figures["sweep_runs"] = runs;
  figures["sweep_local_wall_s"] = local;
  figures["sweep_local_vs_single"] = local / (runs * figures["single_run_wall_s"].get<double>() / 2.0) - 1.0;
  const SweepCollection c = collectSweep((work / "local").string());
  double task_seconds = 0.0;
  for (const SweepRunResult& r : c.results) task_seconds += r.wall_time_s;
  figures["sweep_local_vs_tasks"] = local / (task_seconds / 2.0) - 1.0;

  // 10,000 result files, each a copy of run 0's, under a plan of ten groups.
  {
    const fs::path big = work / "collect";
    nlohmann::json plan = c.plan;
    plan["name"] = "collect bench";
    plan["groups"] = nlohmann::json::array();
    for (int g = 0; g < 10; ++g)
      plan["groups"].push_back({{"label", "group " + std::to_string(g)}, {"base", "default"}});
    plan["runs"] = nlohmann::json::array();
    SweepRunResult r = c.results.at(0);
    for (int i = 0; i < 10000; ++i) {
      const std::string hash = "bench" + std::to_string(i);
      plan["runs"].push_back(
          {{"index", i},
           {"group", i % 10},
           {"draw", i / 10},
           {"seed", i},
           {"base", "default"},
           {"hash", hash},
           {"values", {{"perturbations.gravity_model_mass_error", std::to_string(0.02 + i * 4e-6)}}}});
      r.index = i;
      r.hash = hash;
      fs::create_directories(sweepRunFolder(big.string(), i));
      std::ofstream(sweepRunFolder(big.string(), i) + "/result.json") << sweepRunResultJson(r).dump();
    }
    std::ofstream(big / "sweep.json") << plan.dump();
    figures["sweep_collect_10k_s"] = timed({program, "sweep-collect", big.string()}, work / "collect.log");
  }

  // Submission to result on a Slurm cluster, beyond the run itself.
  if (std::getenv("SLURM_CONF")) {
    const fs::path small = work / "small.yaml";
    std::ofstream(small) << "name: slurm bench\nscenarios: " << scenario << "\ndraws: 2\n";
    timed({program, "sweep", small.string(), "--out", (work / "slurm").string(), "--slurm"},
          work / "slurm.log");
    // When sbatch was called, as the sweep recorded it.
    std::ifstream jobs(work / "slurm" / "slurm" / "jobs.txt");
    std::string id;
    double submitted = 0.0;
    if (!(jobs >> id >> submitted)) throw std::runtime_error("the Slurm sweep recorded no submission");
    double worst = 0.0;
    const SweepCollection s = collectSweep((work / "slurm").string());
    for (const SweepRunResult& r : s.results) {
      const double written =
          modificationTime(fs::path(sweepRunFolder((work / "slurm").string(), r.index)) / "result.json");
      worst = std::max(worst, written - submitted - r.wall_time_s);
    }
    figures["slurm_task_overhead_s"] = worst;
  }
  fs::remove_all(work);
  return figures;
}

}  // namespace baxter
