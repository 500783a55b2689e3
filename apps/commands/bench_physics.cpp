// `mpyr bench physics`: env-steps per second of our Simulator on the stability scenario against
// MuJoCo 2.2.2 stepping the same MJCF (position actuators, one mjData per env) in the same process,
// interleaved round by round so that the noise of a shared machine hits both alike.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "apps/json_text.hpp"
#include "apps/provenance.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/random.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::apps {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kControlPeriod = 1.0 / 30.0;  // s: the policy rate targets are resampled at
const double kCandidateDts[] = {1.0 / 120.0, 1.0 / 240.0, 1.0 / 480.0, 1.0 / 960.0};

// CPU seconds of all threads of the process. Only one engine runs at a time, so the delta over a
// segment is that engine's CPU time: on a shared machine it is the steadier of the two figures.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

int substeps_per_control(double dt) {
  return std::max(1, static_cast<int>(std::lround(kControlPeriod / dt)));
}

// ---- tiny JSON writer: flat enough that a string builder is clearer than a library ----
std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// ---- the MuJoCo peer ----

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

struct MujocoSizes {
  int njmax = 250, nconmax = 64, nstack = 400000;
};

// Loads the MJCF and turns its motors into position servos with the PD gains of the joints' `user`
// fields: force = kp (ctrl - q), damping kd as joint damping (which MuJoCo's Euler integrator
// treats implicitly), force range +-user[3]. The default <size> would give every mjData ~8 MB of
// touched memory (njmax = nconmax = 700); the smaller sizes are ample for one humanoid (the bench
// reports the maximum use) and let hundreds of envs fit in memory. Overflow would raise a warning
// and flag the env.
std::unique_ptr<mjModel, MjModelDeleter> load_mujoco_peer(const EngineOptions& options,
                                                          const MujocoSizes& sizes) {
  char error[1000] = "";
  mjModel* raw = mj_loadXML(options.model_path.c_str(), nullptr, error, sizeof error);
  if (!raw) throw std::runtime_error("MuJoCo could not load " + options.model_path + ": " + error);
  std::unique_ptr<mjModel, MjModelDeleter> m(raw);
  if (m->nuser_jnt < 4)
    throw std::runtime_error(options.model_path +
                             ": joints need user = kp kd _ torque_limit (nuser_jnt " +
                             std::to_string(m->nuser_jnt) + " < 4) for the MuJoCo peer");
  const double gain = options.config.gain_scale;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT)
      throw std::runtime_error(options.model_path + ": actuator " + std::to_string(a) +
                               " does not drive a joint");
    const int j = m->actuator_trnid[2 * a];
    const mjtNum* user = m->jnt_user + j * m->nuser_jnt;
    const double kp = user[0] * gain, kd = user[1] * gain, limit = user[3];
    mjtNum* gainprm = m->actuator_gainprm + a * mjNGAIN;
    mjtNum* biasprm = m->actuator_biasprm + a * mjNBIAS;
    std::fill(gainprm, gainprm + mjNGAIN, 0.0);
    std::fill(biasprm, biasprm + mjNBIAS, 0.0);
    m->actuator_dyntype[a] = mjDYN_NONE;
    m->actuator_gaintype[a] = mjGAIN_FIXED;
    m->actuator_biastype[a] = mjBIAS_AFFINE;
    gainprm[0] = kp;
    biasprm[1] = -kp;
    m->actuator_gear[6 * a] = 1.0;
    m->actuator_ctrllimited[a] = 0;
    m->actuator_forcelimited[a] = limit > 0.0;
    m->actuator_forcerange[2 * a] = -limit;
    m->actuator_forcerange[2 * a + 1] = limit;
    m->dof_damping[m->jnt_dofadr[j]] = kd;
  }
  if (!options.config.contacts) m->opt.disableflags |= mjDSBL_CONTACT;
  if (!options.config.self_collision) {
    // Floor-only contacts: world geoms collide with everything (conaffinity), body geoms with none
    // of each other (contype & conaffinity = 0 between two body geoms).
    for (int g = 0; g < m->ngeom; ++g) {
      const bool world = m->geom_bodyid[g] == 0;
      m->geom_contype[g] = world ? 0 : 1;
      m->geom_conaffinity[g] = world ? 1 : 0;
    }
  }
  m->njmax = sizes.njmax;
  m->nconmax = sizes.nconmax;
  m->nstack = sizes.nstack;
  return m;
}

// One MuJoCo environment on the scenario's random targets, drawn from the same counter-based
// streams as ours (draw index = control step), so both engines track the same target sequence.
struct MujocoEnv {
  std::unique_ptr<mjData, MjDataDeleter> data;
  int env_id = 0;
  long control_step = 0;
  bool failed = false;
  std::string failure;  // why it was flagged, first failure only
  // Simulated time of that failure. mjData::time cannot tell: MuJoCo resets the data itself on a
  // bad acceleration.
  double failure_time_s = 0.0;
};

class MujocoPeer {
 public:
  MujocoPeer(const mjModel* model, const EngineOptions& options) : m_(model), options_(options) {}

  MujocoEnv make_env(int env_id) const {
    MujocoEnv env;
    env.data.reset(mj_makeData(m_));
    if (!env.data) throw std::runtime_error("mj_makeData failed (out of memory?)");
    env.env_id = env_id;
    return env;
  }

  void reset(MujocoEnv& env) const {
    mj_resetData(m_, env.data.get());
    env.control_step = 0;
  }

  // Writes the targets, steps `substeps` times, checks the state. Returns false when the env went
  // bad (a MuJoCo warning, a non-finite value, or our own speed bounds).
  bool control_step(MujocoEnv& env, int substeps) const {
    mjData* d = env.data.get();
    const std::uint64_t draw = static_cast<std::uint64_t>(env.control_step);
    for (int a = 0; a < m_->nu; ++a) {
      const int j = m_->actuator_trnid[2 * a];
      const double rest = m_->qpos0[m_->jnt_qposadr[j]];
      double target =
          rest + scenario_std_ * engine::random_normal(options_.seed, env.env_id, draw, a);
      if (m_->jnt_limited[j])
        target = std::clamp(target, m_->jnt_range[2 * j], m_->jnt_range[2 * j + 1]);
      d->ctrl[a] = target;
    }
    for (int s = 0; s < substeps; ++s) mj_step(m_, d);
    ++env.control_step;
    return check(env);
  }

 private:
  bool check(MujocoEnv& env) const {
    const mjData* d = env.data.get();
    const double elapsed = env.control_step * kControlPeriod;
    static const char* const kWarningNames[mjNWARNING] = {
        "mjWARN_INERTIA", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL", "mjWARN_VGEOMFULL",
        "mjWARN_BADQPOS", "mjWARN_BADQVEL",     "mjWARN_BADQACC",   "mjWARN_BADCTRL"};
    for (int w = 0; w < mjNWARNING; ++w) {
      if (d->warning[w].number > 0) return fail(env, kWarningNames[w], elapsed);
    }
    for (int i = 0; i < m_->nq; ++i)
      if (!std::isfinite(d->qpos[i])) return fail(env, "non-finite qpos", elapsed);
    for (int i = 0; i < m_->nv; ++i) {
      if (!std::isfinite(d->qvel[i])) return fail(env, "non-finite qvel", elapsed);
      const int j = m_->dof_jntid[i];
      const bool linear = m_->jnt_type[j] == mjJNT_FREE && i - m_->jnt_dofadr[j] < 3;
      const double bound =
          linear ? options_.config.max_linear_speed : options_.config.max_angular_speed;
      if (std::fabs(d->qvel[i]) > bound) {
        char reason[120];
        std::snprintf(reason, sizeof reason, "%s speed %.3g %s on dof %d above the bound %.3g",
                      linear ? "root linear" : "angular", std::fabs(d->qvel[i]),
                      linear ? "m/s" : "rad/s", i, bound);
        return fail(env, reason, elapsed);
      }
    }
    return true;
  }
  static bool fail(MujocoEnv& env, const std::string& reason, double time_s) {
    if (!env.failed) {
      env.failure = reason;
      env.failure_time_s = time_s;
    }
    env.failed = true;
    return false;
  }

  const mjModel* m_;
  const EngineOptions& options_;
  double scenario_std_ = engine::PdScenario{}.target_std;
};

struct DtTrial {
  double dt = 0.0;
  int substeps = 0;
  bool survived = false;
  int failed_envs = 0;
  double first_failure_time_s = 0.0;  // simulated time of the earliest failure seen
  std::string reason;
  double wall_s = 0.0;
};

// Runs `envs` environments for `seconds` of simulated time at `dt` on `threads` threads, each
// thread owning a contiguous slice; stops early once any env fails (the dt is rejected anyway).
DtTrial probe_dt(const mjModel* base, const EngineOptions& options, double dt, int envs,
                 double seconds, int threads) {
  DtTrial trial;
  trial.dt = dt;
  trial.substeps = substeps_per_control(dt);
  std::unique_ptr<mjModel, MjModelDeleter> m(mj_copyModel(nullptr, base));
  m->opt.timestep = dt;
  const MujocoPeer peer(m.get(), options);
  const long control_steps = static_cast<long>(std::ceil(seconds / kControlPeriod));
  std::atomic<bool> stop{false};
  std::vector<MujocoEnv> all(envs);
  const auto start = Clock::now();
  auto work = [&](int lo, int hi) {
    for (int e = lo; e < hi && !stop; ++e) {
      all[e] = peer.make_env(e);
      for (long c = 0; c < control_steps; ++c) {
        if (!peer.control_step(all[e], trial.substeps)) {
          stop = true;
          break;
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back(work, envs * t / threads, envs * (t + 1) / threads);
  for (auto& thread : pool) thread.join();
  trial.wall_s = rl::seconds_since(start);
  trial.first_failure_time_s = INFINITY;
  for (const MujocoEnv& env : all) {
    if (!env.failed) continue;
    ++trial.failed_envs;
    if (env.failure_time_s < trial.first_failure_time_s) {
      trial.first_failure_time_s = env.failure_time_s;
      trial.reason = env.failure;
    }
  }
  trial.survived = trial.failed_envs == 0;
  if (trial.survived) trial.reason = "no warning, finite, within speed bounds";
  return trial;
}

// One integrator's dt search; dt 0 when no candidate survived.
struct IntegratorSearch {
  int integrator = mjINT_EULER;
  const char* name = "";
  std::vector<DtTrial> trials;
  double dt = 0.0;
  double probe_control_rate = 0.0;  // control steps per wall second in the surviving probe
};

const std::pair<int, const char*> kIntegrators[] = {{mjINT_EULER, "Euler"}, {mjINT_IMPLICIT, "implicit"}};

// ---- the timed comparison ----

struct Round {
  double ours_rate = 0.0, mujoco_rate = 0.0;          // env-steps per wall second
  double ours_cpu_rate = 0.0, mujoco_cpu_rate = 0.0;  // env-steps per CPU second
  double ratio = 0.0, cpu_ratio = 0.0;                // control steps per second, ours / MuJoCo
};

struct Results {
  double ours_rate = 0.0, ours_wall = 0.0, ours_cpu = 0.0, ours_cpu_rate = 0.0;
  long ours_env_steps = 0;
  int ours_flagged = 0;
  long ours_overflow = 0;
  long ours_substepped = 0;  // env-steps taken as substeps (StepConfig::substeps)
  int ours_most_contacts = 0;  // the most active contacts any env had in a sampled step
  double ours_mean_contacts = 0.0;
  double mujoco_rate = 0.0, mujoco_wall = 0.0, mujoco_cpu = 0.0, mujoco_cpu_rate = 0.0;
  long mujoco_env_steps = 0;
  int mujoco_flagged = 0;
  std::string mujoco_first_failure;
  int mujoco_envs = 0;
  int maxuse_con = 0, maxuse_efc = 0, maxuse_stack = 0;
  std::vector<Round> rounds;
};

struct BenchOptions {
  bool json = false;
  int batch = 4096;
  double seconds = 5.0;
  int rounds = 5;
  int mujoco_envs = 256;  // at most batch unless given
  int probe_envs = 64;
  double probe_seconds = 2.0;
  double warmup = 0.0;
};

std::string dt_search_json(const std::vector<DtTrial>& trials) {
  std::string search = "[";
  for (size_t i = 0; i < trials.size(); ++i) {
    const DtTrial& t = trials[i];
    search += std::string(i ? ", " : "") + "{\"dt\": " + json_number(t.dt) +
              ", \"substeps_per_control\": " + std::to_string(t.substeps) +
              ", \"survived\": " + (t.survived ? "true" : "false") +
              ", \"failed_envs\": " + std::to_string(t.failed_envs) +
              ", \"first_failure_sim_time_s\": " +
              (t.survived ? "null" : json_number(t.first_failure_time_s)) +
              ", \"reason\": " + json_string(t.reason) + ", \"wall_s\": " + json_number(t.wall_s) + "}";
  }
  return search + "]";
}

template <class Real>
int run_bench(const BenchOptions& o, const EngineOptions& options) {
  const bool json = o.json;
  const int batch = o.batch;
  const double seconds = o.seconds;
  const int rounds = o.rounds;
  const int mujoco_envs = o.mujoco_envs;
  const int probe_envs = o.probe_envs;
  const double probe_seconds = o.probe_seconds;
  const double warmup = o.warmup;
  const int threads = options.threads;
  const double ours_dt = options.config.timestep;
  const Machine machine = read_machine();

  // MuJoCo at its best: for each integrator MuJoCo 2.2.2 offers (Euler, implicit) the largest
  // candidate dt at which it survives the scenario, then the stable configuration with the most
  // control steps per second in that probe.
  const MujocoSizes sizes;
  const auto base = load_mujoco_peer(options, sizes);
  std::vector<IntegratorSearch> searches;
  for (const auto& [integrator, name] : kIntegrators) {
    std::unique_ptr<mjModel, MjModelDeleter> variant(mj_copyModel(nullptr, base.get()));
    variant->opt.integrator = integrator;
    IntegratorSearch search{integrator, name, {}, 0.0, 0.0};
    for (double dt : kCandidateDts) {
      search.trials.push_back(probe_dt(variant.get(), options, dt, probe_envs, probe_seconds, threads));
      const DtTrial& t = search.trials.back();
      if (!json)
        std::fprintf(stderr, "bench physics: MuJoCo %s probe dt 1/%.0f: %s (%s)\n", name, 1.0 / dt,
                     t.survived ? "survived" : "rejected", t.reason.c_str());
      if (t.survived) {
        search.dt = dt;
        search.probe_control_rate =
            probe_envs * std::ceil(probe_seconds / kControlPeriod) / std::max(t.wall_s, 1e-9);
        break;
      }
    }
    searches.push_back(std::move(search));
  }
  const IntegratorSearch* chosen = nullptr;
  for (const IntegratorSearch& search : searches)
    if (search.dt > 0.0 && (!chosen || search.probe_control_rate > chosen->probe_control_rate))
      chosen = &search;
  const bool mujoco_stable = chosen != nullptr;
  if (!mujoco_stable) chosen = &searches.front();  // Euler at the smallest dt: timed anyway, flagged
  const double mujoco_dt = mujoco_stable ? chosen->dt : kCandidateDts[std::size(kCandidateDts) - 1];
  const std::vector<DtTrial>& trials = chosen->trials;
  std::unique_ptr<mjModel, MjModelDeleter> m(mj_copyModel(nullptr, base.get()));
  m->opt.integrator = chosen->integrator;
  m->opt.timestep = mujoco_dt;
  const MujocoPeer peer(m.get(), options);
  const int mujoco_substeps = substeps_per_control(mujoco_dt);
  const int ours_substeps = substeps_per_control(ours_dt);

  // Ours.
  engine::Simulator<Real> sim(load_model(options), options.config);
  auto state = sim.make_state(batch);
  engine::PdScenario scenario;
  scenario.seed = options.seed;
  // Untimed: one step allocates the per-thread workspaces; --warmup moves both engines past the
  // first moments from rest (standing) into the fallen, contact-rich regime that follows.
  // Ours advances in chunks of the scenario's resample period (4 steps: one 30 Hz control step at
  // 1/120 s) with Simulator::step(state, 4), exactly as a controller drives it; the warmup is a
  // whole number of chunks so that every chunk starts at a resample.
  const int chunk = scenario.resample_every;
  const long ours_warmup_steps = std::max<long>(chunk, (std::lround(warmup / ours_dt) + chunk - 1) / chunk * chunk);
  for (long s = 0; s < ours_warmup_steps; ++s) {
    engine::update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
  }
  long ours_batch_steps = ours_warmup_steps;

  std::vector<MujocoEnv> envs(mujoco_envs);
  for (int e = 0; e < mujoco_envs; ++e) envs[e] = peer.make_env(e);
  const long mujoco_warmup_controls = std::lround(warmup / kControlPeriod);
  {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        for (int e = mujoco_envs * t / threads; e < mujoco_envs * (t + 1) / threads; ++e)
          for (long c = 0; c < mujoco_warmup_controls; ++c)
            if (!peer.control_step(envs[e], mujoco_substeps)) peer.reset(envs[e]);
      });
    }
    for (auto& thread : pool) thread.join();
  }
  std::vector<int> cursor(threads);  // per MuJoCo thread: next env of its slice, kept across rounds
  for (int t = 0; t < threads; ++t) cursor[t] = mujoco_envs * t / threads;
  std::vector<long> mujoco_controls(mujoco_envs, mujoco_warmup_controls);  // simulated time per env

  Results r;
  r.mujoco_envs = mujoco_envs;
  const double slice = seconds / rounds;
  double contact_sum = 0.0, mujoco_contact_sum = 0.0;
  long contact_samples = 0, mujoco_contact_samples = 0;
  for (int round = 0; round < rounds; ++round) {
    Round rr;
    long steps = 0;
    auto start = Clock::now();
    double cpu_start = process_cpu_seconds();
    double wall = 0.0;
    do {
      engine::update_pd_targets(sim.model(), scenario, state);
      sim.step(state, chunk);
      steps += chunk;
      wall = rl::seconds_since(start);
    } while (wall < slice);
    ours_batch_steps += steps;
    for (int e = 0; e < batch; ++e) {
      contact_sum += state.contact_count[e];
      r.ours_most_contacts = std::max(r.ours_most_contacts, static_cast<int>(state.contact_count[e]));
    }
    contact_samples += batch;
    const double ours_cpu = process_cpu_seconds() - cpu_start;
    rr.ours_rate = static_cast<double>(steps) * batch / wall;
    rr.ours_cpu_rate = static_cast<double>(steps) * batch / ours_cpu;
    r.ours_env_steps += steps * batch;
    r.ours_wall += wall;
    r.ours_cpu += ours_cpu;

    std::vector<long> mj_steps(threads, 0);
    std::vector<double> mj_wall(threads, 0.0);
    auto work = [&](int t) {
      const int lo = mujoco_envs * t / threads, hi = mujoco_envs * (t + 1) / threads;
      if (lo == hi) return;
      const auto begin = Clock::now();
      double elapsed = 0.0;
      do {
        MujocoEnv& env = envs[cursor[t]];
        if (!peer.control_step(env, mujoco_substeps)) {
          // Flagged envs restart from rest, like a reset in training; they stay counted.
          // mj_resetData clears the warning counters too.
          peer.reset(env);
        }
        mj_steps[t] += mujoco_substeps;
        ++mujoco_controls[cursor[t]];
        cursor[t] = cursor[t] + 1 < hi ? cursor[t] + 1 : lo;
        elapsed = rl::seconds_since(begin);
      } while (elapsed < slice);
      mj_wall[t] = elapsed;
    };
    cpu_start = process_cpu_seconds();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
    for (auto& thread : pool) thread.join();
    const double mujoco_cpu = process_cpu_seconds() - cpu_start;
    long round_mj_steps = 0;
    double round_mj_wall = 0.0;
    for (int t = 0; t < threads; ++t) {
      round_mj_steps += mj_steps[t];
      round_mj_wall = std::max(round_mj_wall, mj_wall[t]);
    }
    rr.mujoco_rate = round_mj_steps / round_mj_wall;
    rr.mujoco_cpu_rate = round_mj_steps / mujoco_cpu;
    r.mujoco_env_steps += round_mj_steps;
    r.mujoco_wall += round_mj_wall;
    r.mujoco_cpu += mujoco_cpu;
    rr.ratio = (rr.ours_rate / ours_substeps) / (rr.mujoco_rate / mujoco_substeps);
    rr.cpu_ratio = (rr.ours_cpu_rate / ours_substeps) / (rr.mujoco_cpu_rate / mujoco_substeps);
    for (const MujocoEnv& env : envs) mujoco_contact_sum += env.data->ncon;
    mujoco_contact_samples += mujoco_envs;
    r.rounds.push_back(rr);
  }
  r.ours_rate = r.ours_env_steps / r.ours_wall;
  r.mujoco_rate = r.mujoco_env_steps / r.mujoco_wall;
  r.ours_cpu_rate = r.ours_env_steps / r.ours_cpu;
  r.mujoco_cpu_rate = r.mujoco_env_steps / r.mujoco_cpu;
  const double cpu_ratio =
      (r.ours_cpu_rate / ours_substeps) / (r.mujoco_cpu_rate / mujoco_substeps);
  r.ours_mean_contacts = contact_sum / std::max<long>(1, contact_samples);
  const double mujoco_mean_contacts =
      mujoco_contact_sum / std::max<long>(1, mujoco_contact_samples);
  const double ours_sim_seconds = ours_batch_steps * ours_dt;
  double mujoco_sim_seconds = 0.0;
  for (long c : mujoco_controls) mujoco_sim_seconds += c * kControlPeriod;
  mujoco_sim_seconds /= mujoco_envs;
  for (int e = 0; e < batch; ++e) {
    r.ours_flagged += state.flagged[e];
    r.ours_overflow += state.contact_overflow[e];
    r.ours_substepped += state.substepped[e];
  }
  for (const MujocoEnv& env : envs) {
    if (env.failed) {
      if (r.mujoco_flagged == 0) r.mujoco_first_failure = env.failure;
      ++r.mujoco_flagged;
    }
    r.maxuse_con = std::max(r.maxuse_con, env.data->maxuse_con);
    r.maxuse_efc = std::max(r.maxuse_efc, env.data->maxuse_efc);
    r.maxuse_stack = std::max(r.maxuse_stack, env.data->maxuse_stack);
  }
  const double ours_control = r.ours_rate / ours_substeps,
               mujoco_control = r.mujoco_rate / mujoco_substeps;
  const double ratio = ours_control / mujoco_control;
  std::vector<double> ratios;
  for (const Round& rr : r.rounds) ratios.push_back(rr.ratio);
  std::sort(ratios.begin(), ratios.end());
  const double ratio_median = ratios[ratios.size() / 2];

  if (json) {
    std::string o = "{\n";
    auto field = [&](const std::string& name, const std::string& value, bool last = false) {
      o += "  " + json_string(name) + ": " + value + (last ? "\n" : ",\n");
    };
    field("ours_env_steps_per_s", json_number(r.ours_rate));
    field("ours_dt", json_number(ours_dt));
    field("ours_substeps_per_control", std::to_string(ours_substeps));
    field("ours_control_steps_per_s", json_number(ours_control));
    field("ours_env_steps", std::to_string(r.ours_env_steps));
    field("ours_wall_s", json_number(r.ours_wall));
    field("ours_env_steps_per_cpu_s", json_number(r.ours_cpu_rate));
    field("ours_cpu_share", json_number(r.ours_cpu / (r.ours_wall * threads)));
    field("ours_flagged_envs", std::to_string(r.ours_flagged));
    field("ours_contact_overflow", std::to_string(r.ours_overflow));
    field("ours_substepped_env_steps", std::to_string(r.ours_substepped));
    field("ours_mean_active_contacts", json_number(r.ours_mean_contacts));
    field("ours_most_active_contacts", std::to_string(r.ours_most_contacts));
    field("ours_sim_seconds_per_env", json_number(ours_sim_seconds));
    field("mujoco_env_steps_per_s", json_number(r.mujoco_rate));
    field("mujoco_dt", json_number(mujoco_dt));
    field("mujoco_dt_stable", mujoco_stable ? "true" : "false");
    field("mujoco_substeps_per_control", std::to_string(mujoco_substeps));
    field("mujoco_control_steps_per_s", json_number(mujoco_control));
    field("mujoco_env_steps", std::to_string(r.mujoco_env_steps));
    field("mujoco_wall_s", json_number(r.mujoco_wall));
    field("mujoco_env_steps_per_cpu_s", json_number(r.mujoco_cpu_rate));
    field("mujoco_cpu_share", json_number(r.mujoco_cpu / (r.mujoco_wall * threads)));
    field("mujoco_envs", std::to_string(r.mujoco_envs));
    field("mujoco_mean_contacts", json_number(mujoco_mean_contacts));
    field("mujoco_sim_seconds_per_env", json_number(mujoco_sim_seconds));
    field("mujoco_flagged_envs", std::to_string(r.mujoco_flagged));
    field("mujoco_first_failure", r.mujoco_flagged ? json_string(r.mujoco_first_failure) : "null");
    field("mujoco_version", json_string(mj_versionString()));
    field("mujoco_integrator", json_string(chosen->name));
    std::string integrators = "[";
    for (size_t i = 0; i < searches.size(); ++i) {
      const IntegratorSearch& search = searches[i];
      integrators += std::string(i ? ", " : "") + "{\"integrator\": " + json_string(search.name) +
                     ", \"stable_dt\": " + (search.dt > 0.0 ? json_number(search.dt) : "null") +
                     ", \"probe_control_steps_per_s\": " +
                     (search.dt > 0.0 ? json_number(search.probe_control_rate) : "null") +
                     ", \"dt_search\": " + dt_search_json(search.trials) + "}";
    }
    integrators += "]";
    field("mujoco_integrators", integrators);
    field("mujoco_sizes", "{\"njmax\": " + std::to_string(sizes.njmax) +
                              ", \"nconmax\": " + std::to_string(sizes.nconmax) +
                              ", \"nstack\": " + std::to_string(sizes.nstack) +
                              ", \"maxuse_efc\": " + std::to_string(r.maxuse_efc) +
                              ", \"maxuse_con\": " + std::to_string(r.maxuse_con) +
                              ", \"maxuse_stack\": " + std::to_string(r.maxuse_stack) + "}");
    field("mujoco_dt_search", dt_search_json(trials));
    field("mujoco_dt_probe",
          "{\"envs\": " + std::to_string(probe_envs) +
              ", \"sim_seconds\": " + json_number(probe_seconds) + ", \"note\": " +
              json_string("largest dt first; a dt is rejected at the first env with a MuJoCo "
                          "warning, a non-finite qpos/qvel or a speed above the bounds") +
              "}");
    field("control_step_ratio", json_number(ratio));
    field("physics_step_ratio", json_number(r.ours_rate / r.mujoco_rate));
    field("control_step_ratio_cpu", json_number(cpu_ratio));
    std::string per_round = "[";
    for (size_t i = 0; i < r.rounds.size(); ++i)
      per_round += std::string(i ? ", " : "") +
                   "{\"ours_env_steps_per_s\": " + json_number(r.rounds[i].ours_rate) +
                   ", \"mujoco_env_steps_per_s\": " + json_number(r.rounds[i].mujoco_rate) +
                   ", \"ours_env_steps_per_cpu_s\": " + json_number(r.rounds[i].ours_cpu_rate) +
                   ", \"mujoco_env_steps_per_cpu_s\": " + json_number(r.rounds[i].mujoco_cpu_rate) +
                   ", \"control_step_ratio\": " + json_number(r.rounds[i].ratio) +
                   ", \"control_step_ratio_cpu\": " + json_number(r.rounds[i].cpu_ratio) + "}";
    per_round += "]";
    field("control_step_ratio_median", json_number(ratio_median));
    field("control_step_ratio_min", json_number(ratios.front()));
    field("control_step_ratio_max", json_number(ratios.back()));
    field("rounds", per_round);
    field("threads", std::to_string(threads));
    field("batch", std::to_string(batch));
    field("precision", json_string(options.precision));
    field("seconds_per_engine", json_number(seconds));
    field("rounds_count", std::to_string(rounds));
    field("warmup_sim_seconds", json_number(warmup));
    field("seed", std::to_string(options.seed));
    field("gain_scale", json_number(options.config.gain_scale));
    field("contacts", options.config.contacts ? "true" : "false");
    field("self_collision", options.config.self_collision ? "true" : "false");
    field("model", json_string(options.model_path));
    field("machine",
          "{\"cpu_model\": " + json_string(machine.cpu_model) +
              ", \"cpu_mhz\": " + json_number(machine.cpu_mhz) +
              ", \"logical_cpus\": " + std::to_string(machine.logical_cpus) +
              ", \"avx512f\": " + (machine.avx512f ? "true" : "false") + "}",
          true);
    o += "}\n";
    std::fputs(o.c_str(), stdout);
  } else {
    std::printf("machine: %s, %d logical CPUs, %.0f MHz (cpuinfo)\n", machine.cpu_model.c_str(),
                machine.logical_cpus, machine.cpu_mhz);
    std::printf("batch %d, %d thread(s), %s, %.1f s per engine in %d interleaved rounds\n\n", batch,
                threads, options.precision.c_str(), seconds, rounds);
    std::printf("MuJoCo dt search per integrator (%d envs x %.1f s simulated each):\n", probe_envs,
                probe_seconds);
    for (const IntegratorSearch& search : searches) {
      for (const DtTrial& t : search.trials)
        std::printf("  %-8s dt 1/%-4.0f %-9s %3d envs failed  %s\n", search.name, 1.0 / t.dt,
                    t.survived ? "survived" : "rejected", t.failed_envs, t.reason.c_str());
      if (search.dt > 0.0)
        std::printf("  %-8s stable at dt 1/%.0f: %.0f control steps/s in the probe\n", search.name,
                    1.0 / search.dt, search.probe_control_rate);
    }
    std::printf("timed: MuJoCo %s at dt 1/%.0f\n", chosen->name, 1.0 / mujoco_dt);
    std::printf("\n%-8s %10s %9s %14s %14s %16s %10s %8s\n", "engine", "dt", "substeps",
                "env-steps/s", "per CPU s", "control steps/s", "CPU share", "flagged");
    std::printf("%-8s   1/%-6.0f %9d %14.0f %14.0f %16.0f %10.2f %8d\n", "ours", 1.0 / ours_dt,
                ours_substeps, r.ours_rate, r.ours_cpu_rate, ours_control,
                r.ours_cpu / (r.ours_wall * threads), r.ours_flagged);
    std::printf("%-8s   1/%-6.0f %9d %14.0f %14.0f %16.0f %10.2f %8d%s\n", "MuJoCo",
                1.0 / mujoco_dt, mujoco_substeps, r.mujoco_rate, r.mujoco_cpu_rate, mujoco_control,
                r.mujoco_cpu / (r.mujoco_wall * threads), r.mujoco_flagged,
                mujoco_stable ? "" : "  (no stable dt found)");
    std::printf(
        "\ncontrol_step_ratio %.2f wall, %.2f CPU time (rounds, wall: median %.2f, min %.2f, max "
        "%.2f); physics_step_ratio %.2f\n",
        ratio, cpu_ratio, ratio_median, ratios.front(), ratios.back(), r.ours_rate / r.mujoco_rate);
    std::printf(
        "ours: %.2f active contacts per env on average, %d at most, %ld contact overflows, %ld "
        "env-steps substepped, %.2f s simulated per env\n",
        r.ours_mean_contacts, r.ours_most_contacts, r.ours_overflow, r.ours_substepped, ours_sim_seconds);
    std::printf("MuJoCo: %d envs, %.2f contacts per env on average, %.2f s simulated per env\n",
                r.mujoco_envs, mujoco_mean_contacts, mujoco_sim_seconds);
  }
  return 0;
}

// MuJoCo's default handler prints each warning and appends it to MUJOCO_LOG.TXT in the working
// directory; the bench reads the counters in mjData::warning instead and reports them itself.
void ignore_mujoco_warning(const char*) {}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto engine = std::make_shared<EngineOptions>();
  cli::add_flag(app, "json", o->json, "print the results as one JSON object");
  cli::add_int(app, "batch", o->batch, 1, 1 << 20, "envs of our engine, stepped at once");
  cli::add_number(app, "seconds", o->seconds, 0.01, 1e5, "wall time per engine");
  cli::add_int(app, "rounds", o->rounds, 1, 1000, "interleaved rounds the time is split into");
  cli::add_number(app, "warmup", o->warmup, 0.0, 1e4,
                  "simulated seconds both engines run untimed first");
  cli::default_text(cli::add_int(app, "mujoco-envs", o->mujoco_envs, 1, 1 << 16, "MuJoCo's envs"),
                    "the smaller of --batch and 256");
  cli::add_int(app, "probe-envs", o->probe_envs, 1, 1 << 16, "envs of MuJoCo's dt search");
  cli::add_number(app, "probe-seconds", o->probe_seconds, 0.0, 1e4,
                  "simulated seconds of each dt the search tries");
  add_engine_options(app, *engine);
  return [o, engine](const cli::Invocation& call) {
    if (!call.given("mujoco-envs")) o->mujoco_envs = std::min(o->batch, o->mujoco_envs);
    finish_engine_options(*engine);
    mju_user_warning = ignore_mujoco_warning;
    return engine->precision == "double" ? run_bench<double>(*o, *engine)
                                         : run_bench<float>(*o, *engine);
  };
}

const cli::Registrar registrar(
    {"bench physics",
     "env-steps/s of our engine vs MuJoCo 2.2.2 on the random-PD-target scenario, "
     "in the same run",
     setup});

}  // namespace
}  // namespace mpyr::apps
