// baxter-bench --sweep: what a sweep costs beyond its runs, measured by
// running the built baxter-draw as a user does.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace baxter {

// The figures (each with a line in the README):
//   single_run_wall_s      `baxter-draw run scenarios/default.yaml`, alone, process wall
//   sweep_runs             the runs of the local sweep (runs)
//   sweep_local_wall_s     `baxter-draw sweep` of that many default smileys (random gravity model
//                          error) with --jobs 2, process wall, the report included
//   sweep_local_vs_single  sweep_local_wall_s / (runs × single_run_wall_s / 2) - 1
//   sweep_local_vs_tasks   sweep_local_wall_s / (sum of its tasks' wall times / 2) - 1: the pool's
//                          and the collect step's share
//   sweep_collect_10k_s    `baxter-draw sweep-collect` of 10,000 result files (each a copy of a real
//                          run's), process wall: results.sqlite, sweep.html and the box plots
//   slurm_task_overhead_s  with SLURM_CONF set (a cluster to submit to): for a sweep of 2 runs
//                          submitted as a job array on a node with at least 2 CPUs, the largest of
//                          (result written - sbatch called - the task's own wall time, from its
//                          process's start)
// program is baxter-draw; work_dir a scratch folder (removed at the end).
nlohmann::json measureSweeps(const std::string& program, const std::string& scenarios_dir, int runs,
                             const std::string& work_dir);

}  // namespace baxter
