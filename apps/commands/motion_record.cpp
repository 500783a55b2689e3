// `mpyr motion record`: writes clips of a motion set as a trajectory file (one env per clip,
// 30 Hz), so that `mpyr render` and `mpyr view` can show reference motion like any rollout.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/teacher_setup.hpp"
#include "engine/step.hpp"
#include "engine/trajectory.hpp"
#include "humanoid/body_state.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/root_assist.hpp"
#include "humanoid/trajectory_poses.hpp"

namespace mpyr::apps {
namespace {

struct RecordOptions {
  std::vector<std::string> set;
  std::string out, clips;
  double seconds = 1e9;
  bool simulate = false;
  TeacherOptions teacher;
};

int motion_record(const RecordOptions& o) {
  const std::string& out = o.out;
  const std::string& clip_list = o.clips;
  const double max_seconds = o.seconds;
  const bool simulate = o.simulate;
  TeacherOptions options = o.teacher;
  finish_teacher_options(options);
  if (out.empty()) throw cli::UsageError("motion record: give --out FILE.traj");
  if (!o.set.empty()) options.motions = o.set[0];

  const engine::Model model = load_model(options.engine);
  auto motions = load_motions(options.motions, model);
  std::vector<int> clips;
  if (clip_list.empty()) {
    for (int c = 0; c < motions->clip_count(); ++c) clips.push_back(c);
  } else {
    std::stringstream names(clip_list);
    std::string name;
    while (std::getline(names, name, ',')) {
      int found = -1;
      for (int c = 0; c < motions->clip_count(); ++c)
        if (motions->clip(c).name == name) found = c;
      if (found < 0) throw cli::UsageError("motion record: --clips names '" + name + "', not a clip of " + options.motions);
      clips.push_back(found);
    }
  }
  const int envs = static_cast<int>(clips.size());
  double duration = 0.0;
  for (int c : clips) duration = std::max(duration, motions->duration(c));
  duration = std::min(duration, max_seconds);
  const double dt = 1.0 / 30.0;
  const int frames = static_cast<int>(duration / dt) + 1;

  engine::TrajectoryRecorder recorder(model, envs, dt);
  engine::Trajectory trajectory = recorder.trajectory();
  std::vector<std::string> labels;
  for (int c : clips) labels.push_back(motions->clip(c).name);
  trajectory.env_labels = labels;
  trajectory.label = "reference clips of " + options.motions;
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  humanoid::MotionFrameBatch batch;
  std::vector<double> times(envs);
  std::vector<float> poses(static_cast<size_t>(envs) * model.nbody() * 7);
  auto reference_at = [&](double t) {
    for (int e = 0; e < envs; ++e) times[e] = std::min(t, motions->duration(clips[e]));
    motions->sample(clips, times, batch);
  };
  if (!simulate) {
    for (int f = 0; f < frames; ++f) {
      reference_at(f * dt);
      humanoid::trajectory_poses(model, layout, batch, envs, poses);
      trajectory.poses.insert(trajectory.poses.end(), poses.begin(), poses.end());
    }
    trajectory.frame_count = frames;
    engine::write_trajectory(trajectory, out);
    std::printf("trajectory %s: %d clips, %d frames at 30 Hz\n", out.c_str(), envs, frames);
    return 0;
  }
  // --simulate: PD tracking of each clip in the engine (targets = reference hinge angles, tracking
  // gains) with the root held on its reference; the clip rides along as a ghost.
  engine::Simulator<float> sim(model, options.engine.config);
  auto state = sim.make_state(envs);
  reference_at(0.0);
  const std::vector<int> env_ids = [&] {
    std::vector<int> ids(envs);
    for (int e = 0; e < envs; ++e) ids[e] = e;
    return ids;
  }();
  humanoid::set_reference_state(model, layout, batch, env_ids, state);
  engine::TrajectoryRecorder rollout(model, envs, dt);
  rollout.set_env_labels(labels);
  rollout.set_label("PD tracking with the root held on the reference (gain scale " +
                    std::to_string(options.engine.config.gain_scale) + ")");
  const double h = options.engine.config.timestep;
  const int substeps = static_cast<int>(dt / h + 0.5);
  for (int f = 0; f < frames; ++f) {
    reference_at(f * dt);
    rollout.capture(state);
    humanoid::trajectory_poses(model, layout, batch, envs, poses);
    rollout.capture_reference("reference", poses);
    for (int s = 0; s < substeps; ++s) {
      const double t = f * dt + s * h;
      reference_at(t);
      humanoid::hold_root_on_reference(layout, batch, state);
      reference_at(t + h);
      humanoid::set_pd_targets_from_reference(layout, batch, state);
      sim.step(state);
    }
  }
  rollout.write(out);
  std::printf("trajectory %s: %d PD-held rollouts with their clips as ghosts, %d frames at 30 Hz\n", out.c_str(), envs,
              frames);
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  cli::default_text(cli::add_positionals(app, "SET", o->set, 0, 1, "the motion set (as --motions)"),
                    "--motions");
  cli::add_string(app, "out", o->out, "the trajectory written", "FILE.traj");
  cli::default_text(cli::add_string(app, "clips", o->clips, "the clips recorded", "NAME,..."),
                    "every clip");
  cli::add_number(app, "seconds", o->seconds, 0.0, 1e9, "the longest stretch of a clip");
  cli::add_flag(app, "simulate", o->simulate,
                "record PD-held rollouts of the clips (the clips ride along as ghosts)");
  add_teacher_options(app, o->teacher, 1);
  return [o](const cli::Invocation&) { return motion_record(*o); };
}

const cli::Registrar registrar(
    {"motion record",
     "write motion-set clips (or, with --simulate, PD-held rollouts of them) as a trajectory file",
     setup});

}  // namespace
}  // namespace mpyr::apps
