#include "tests/widgets/test_study.h"

#include <algorithm>
#include <cmath>
#include <unistd.h>

#include "engine/scene/scene_json.h"
#include "tests/support/shared_data.h"

namespace intentscope::testing {
namespace {

using study::BlockType;

Eigen::Vector3d Lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) {
  return a + std::clamp(s, 0.0, 1.0) * (b - a);
}

study::Trial MakeTrial(const scene::Scene& scene, BlockType block, int index, const std::string& pick,
                       const std::string& place) {
  study::Trial trial;
  const Hand hand = block == BlockType::kLeft ? Hand::kLeft : Hand::kRight;
  trial.info.id = "P01-" + std::string(study::ToString(block)) + "-0" + std::to_string(index);
  trial.info.participant = "P01";
  trial.info.block = block;
  trial.info.index = index;
  trial.info.pick_target = pick;
  trial.info.place_target = place;
  trial.info.cue_color = "yellow";
  for (std::size_t i : scene.pickables()) trial.object_ids.push_back(scene.object(i).id);

  const scene::SceneObject& pickObject = scene.object(*scene.IndexOf(pick));
  const scene::SceneObject& placeObject = scene.object(*scene.IndexOf(place));
  const Eigen::Vector3d above(0.0, 0.0, 0.5 * pickObject.shape.height() + 0.07);
  const Eigen::Vector3d rest = scene.object(*scene.HandIndex(hand)).pose.position;
  const Eigen::Vector3d grasp = pickObject.pose.position + above;
  const Eigen::Vector3d drop =
      placeObject.pose.position + Eigen::Vector3d(0, 0, 0.5 * pickObject.shape.height() + 0.005) + above;
  const Eigen::Vector3d eye(0.0, -0.25, 0.45);
  const Eigen::Quaterniond headDown(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitX()));

  const auto frames = static_cast<std::size_t>(kTestTrialSeconds * kTestFrameRate) + 1;
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / kTestFrameRate;
    trial.time.push_back(t);
    study::GazeSample gaze;
    gaze.origin = eye;
    const Eigen::Vector3d fixated = t < 1.0 ? pickObject.pose.position : placeObject.pose.position;
    gaze.direction = (fixated - eye).normalized();
    gaze.valid = !(t >= 0.50 && t < 0.65);
    trial.gaze.push_back(gaze);
    trial.head.push_back({eye, headDown});

    const Eigen::Vector3d acting = t < 1.0 ? Lerp(rest, grasp, t) : Lerp(grasp, drop, t - 1.0);
    for (Hand h : kBothHands) {
      study::HandSample sample;
      sample.pose.position = h == hand ? acting : scene.object(*scene.HandIndex(h)).pose.position;
      sample.trigger = h == hand && t >= 1.0 && f + 1 < frames;
      sample.valid = true;
      trial.hands[Index(h)].push_back(sample);
    }
    for (const std::string& id : trial.object_ids) {
      scene::Pose pose = scene.object(*scene.IndexOf(id)).pose;
      if (id == pick && t >= 1.0) pose.position = acting - above;
      trial.object_poses.push_back(pose);
    }
  }
  return trial;
}

}  // namespace

study::LoadedStudy MakeTestStudy() {
  study::LoadedStudy loaded;
  study::Study& s = loaded.study;
  s.name = "gui-test-study";
  s.scene = scene::LoadScene(ResourceDir() / "scenes" / "pick-place-12.json");
  s.frame_rate = kTestFrameRate;
  study::Participant p;
  p.id = "P01";
  study::Block right{BlockType::kRight, {}};
  right.trials.push_back(MakeTrial(s.scene, BlockType::kRight, 0, "a3", "b4"));
  right.trials.push_back(MakeTrial(s.scene, BlockType::kRight, 1, "a4", "b3"));
  study::Block left{BlockType::kLeft, {}};
  left.trials.push_back(MakeTrial(s.scene, BlockType::kLeft, 0, "a1", "b1"));
  left.trials.push_back(MakeTrial(s.scene, BlockType::kLeft, 1, "a0", "b2"));
  p.blocks = {right, left};
  s.participants.push_back(p);
  loaded.labels = study::DefaultLabels(s);
  return loaded;
}

std::filesystem::path SaveTestStudy(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("intentscope-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const study::LoadedStudy loaded = MakeTestStudy();
  study::SaveStudy(loaded.study, loaded.labels, dir);
  return dir;
}

}  // namespace intentscope::testing
