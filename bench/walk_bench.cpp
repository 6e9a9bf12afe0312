// Benchmarks of the simulation loop (Google Benchmark), reported in one run as ratios, like for
// like (issue 16):
//   BareReplay     bare MuJoCo (mj_step, no controller) replaying open loop the joint torques the
//                  controlled walk applied at every 900 Hz step, from the same start state, over
//                  the span in which the replay still walks as the controlled run did
//   ControlledWalk the walking controller + hybrid dynamics over the same span from the same start:
//                  the loop every result comes from
//   Evaluation20s  one objective evaluation (10 s reference + 10 s mirror) as the optimiser runs it
// The walk is the shipped default's: data/theta/default.json's θ under its controller block.
// Both step the same body through the same contacts, so their ratio is the controller's own cost.
// The replay's contact count and pelvis height per step are compared with the controlled run's
// (printed), so a reader can see that it is the same walk. The last line printed is a JSON
// summary: steps per second of each (per CPU second, Google Benchmark's rate counters), their
// ratio, the replay check and the wall and CPU time of one 20 s evaluation.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "character/character.h"
#include "character/mjcf.h"
#include "motion/retarget.h"
#include "params/theta_file.h"
#include "rollout/objective.h"
#include "rollout/walker.h"

namespace kw {
namespace {

struct World {
  Skeleton skeleton = make_character();
  ModelPtr model = load_model(make_mjcf(skeleton));
  std::shared_ptr<const ReferenceMotion> reference = std::make_shared<const ReferenceMotion>(
      skeleton, load_motion_bvh(skeleton, std::string(KW_DATA_DIR) + "/base_walk.bvh"));
  ThetaFile shipped = read_theta_file(std::string(KW_DATA_DIR) + "/theta/default.json");
  RolloutOptions rollout = [this] {
    RolloutOptions o;
    apply_controller_block(shipped.controller, o);
    return o;
  }();
  const Theta& theta() const { return shipped.theta; }
};

World& world() {
  static World w;
  return w;
}

// How long the controlled walk is recorded, and when the replay no longer counts as the same walk.
struct ReplaySettings {
  double record_s = 5.0;            // s of the controlled walk recorded
  double max_pelvis_diff_m = 0.01;  // the replay's pelvis may differ this much in height
};

// Per 900 Hz step of a run: contacts and pelvis height after the step.
struct StepTrace {
  std::vector<int> contacts;
  std::vector<double> pelvis_z;  // m
  void add(const Simulation& sim) {
    contacts.push_back(sim.data()->ncon);
    pelvis_z.push_back(sim.root_position().z());
  }
};

// The controlled walk's torques and the replay's check, computed once.
struct Replay {
  std::vector<double> torques;  // steps × nv, qfrc_applied of each step
  StepTrace controlled, replayed;
  long span_steps = 0;  // steps from the start in which the replay still walks (whole frames)
  int nv = 0;
};

// the standard start: upright on the reference's first frame, moving with it (Walker::reset)
void reset_to_start(Simulation& sim) {
  const World& w = world();
  const Pose start = w.reference->frame(0), next = w.reference->frame(1);
  sim.reset(start, &next, 1.0 / w.reference->fps());
}

// one open-loop step: the recorded torques into qfrc_applied, then plain mj_step
void replay_step(const mjModel* m, mjData* d, const double* tau) {
  std::copy(tau, tau + m->nv, d->qfrc_applied);
  mj_step(m, d);
}

const Replay& replay() {
  static const Replay r = [] {
    const World& w = world();
    const ReplaySettings settings;
    const mjModel* m = w.model.get();
    Replay out;
    out.nv = m->nv;
    // the controlled walk, recording what it applied
    Walker walker(w.skeleton, m, w.reference, w.rollout);
    walker.set_step_observer([&](const Simulation& sim) {
      out.torques.insert(out.torques.end(), sim.data()->qfrc_applied,
                         sim.data()->qfrc_applied + m->nv);
      out.controlled.add(sim);
    });
    const int frames = static_cast<int>(std::lround(settings.record_s * w.reference->fps()));
    for (int k = 0; k < frames && !walker.step(w.theta()).fell; ++k) {
    }
    // the replay from the same start, until its pelvis leaves the controlled run's
    Simulation sim(w.skeleton, m);
    reset_to_start(sim);
    const long steps = static_cast<long>(out.controlled.contacts.size());
    for (long s = 0; s < steps; ++s) {
      replay_step(m, sim.data(), &out.torques[s * m->nv]);
      out.replayed.add(sim);
      if (std::abs(out.replayed.pelvis_z[s] - out.controlled.pelvis_z[s]) >
          settings.max_pelvis_diff_m)
        break;
      out.span_steps = s + 1;
    }
    const long per_frame = std::lround(1.0 / (w.reference->fps() * m->opt.timestep));
    out.span_steps -= out.span_steps % per_frame;
    return out;
  }();
  return r;
}

void BareReplay(benchmark::State& state) {
  const World& w = world();
  const Replay& r = replay();
  Simulation sim(w.skeleton, w.model.get());
  for (auto _ : state) {
    state.PauseTiming();
    reset_to_start(sim);
    state.ResumeTiming();
    mjData* d = sim.data();
    for (long s = 0; s < r.span_steps; ++s) replay_step(w.model.get(), d, &r.torques[s * r.nv]);
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(r.span_steps),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void ControlledWalk(benchmark::State& state) {
  const World& w = world();
  RolloutOptions o = w.rollout;
  o.seconds = replay().span_steps * w.model->opt.timestep;
  long steps = 0;
  for (auto _ : state) {
    const RolloutResult r = run_rollout(w.skeleton, w.model.get(), w.reference, w.theta(), o);
    steps += r.physics_steps;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void Evaluation20s(benchmark::State& state) {
  World& w = world();
  ObjectiveOptions o;
  o.rollout = w.rollout;
  for (auto _ : state) {
    const ObjectiveResult r =
        evaluate_objective(w.skeleton, w.model.get(), *w.reference, w.theta(), o);
    benchmark::DoNotOptimize(r.E);
  }
}

BENCHMARK(BareReplay)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(ControlledWalk)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(Evaluation20s)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// keeps every run's results for the summary
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  // without colours: their escape codes would otherwise start the JSON line
  SummaryReporter() : ConsoleReporter(OO_Tabular) {}
  std::map<std::string, Run> runs;
  void ReportRuns(const std::vector<Run>& reports) override {
    for (const Run& r : reports) runs[r.run_name.function_name] = r;
    ConsoleReporter::ReportRuns(reports);
  }
};

// How closely the replay follows the controlled walk over its span.
nlohmann::json replay_check(const Replay& r) {
  const long n = r.span_steps;
  double c_sum = 0.0, r_sum = 0.0, z_diff = 0.0;
  long same = 0;
  for (long s = 0; s < n; ++s) {
    c_sum += r.controlled.contacts[s];
    r_sum += r.replayed.contacts[s];
    same += r.controlled.contacts[s] == r.replayed.contacts[s];
    z_diff = std::max(z_diff, std::abs(r.controlled.pelvis_z[s] - r.replayed.pelvis_z[s]));
  }
  const double dt = world().model->opt.timestep;
  return {{"recorded_s", r.controlled.contacts.size() * dt},
          {"span_s", n * dt},
          {"span_steps", n},
          {"contacts_per_step_controlled", n ? c_sum / n : 0.0},
          {"contacts_per_step_replay", n ? r_sum / n : 0.0},
          {"steps_same_contact_count", n ? static_cast<double>(same) / n : 0.0},
          {"pelvis_height_max_diff_m", z_diff}};
}

// the two runs side by side every 0.25 s of the span: contacts and pelvis height
void print_replay_trace(const Replay& r) {
  const long every = std::lround(0.25 / world().model->opt.timestep);
  std::printf(
      "replay check (every 0.25 s): t, contacts controlled/replay, pelvis z controlled/"
      "replay (m)\n");
  for (long s = every - 1; s < r.span_steps; s += every)
    std::printf("  %5.2f  %2d / %2d  %.4f / %.4f\n", (s + 1) * world().model->opt.timestep,
                r.controlled.contacts[s], r.replayed.contacts[s], r.controlled.pelvis_z[s],
                r.replayed.pelvis_z[s]);
}

}  // namespace
}  // namespace kw

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const kw::Replay& replay = kw::replay();
  kw::print_replay_trace(replay);
  kw::SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto rate = [&](const char* name) {
    auto it = reporter.runs.find(name);
    return it == reporter.runs.end() ? 0.0 : it->second.counters.at("steps_per_s").value;
  };
  const double bare = rate("BareReplay"), controlled = rate("ControlledWalk");
  nlohmann::json j = {{"bare_replay_steps_per_s", bare},
                      {"controller_steps_per_s", controlled},
                      {"ratio", bare > 0 ? controlled / bare : 0.0},
                      {"replay", kw::replay_check(replay)}};
  auto eval = reporter.runs.find("Evaluation20s");
  if (eval != reporter.runs.end()) {
    j["evaluation_20s_wall_s"] = eval->second.GetAdjustedRealTime() / 1000.0;  // ms -> s
    // the CPU time too: on a shared core the wall time counts the other processes' turns
    j["evaluation_20s_cpu_s"] = eval->second.GetAdjustedCPUTime() / 1000.0;
  }
  std::printf("%s\n", j.dump().c_str());
  return 0;
}
