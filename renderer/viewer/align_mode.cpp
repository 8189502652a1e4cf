#include "viewer/align_mode.hpp"

#include <cstdio>

#include "math/axis_angle.hpp"
#include "math/quaternion.hpp"
#include "render/align_posing.hpp"
#include "scene/scene_json.hpp"

namespace orbit::viewer {
namespace {

align::IcpOptions optionsFor(align::Method method) {
  align::IcpOptions o;
  o.method = method;
  o.criteria.maxIterations = 1000;  // the user decides when to stop pressing N
  return o;
}

}  // namespace

scene::Scene alignmentScene(const std::string& source, const std::string& target) {
  scene::Scene scene = scene::sceneForObj(target);
  scene.meshes.front().color = glm::vec3(0.75f, 0.75f, 0.78f);
  scene::MeshInstance moving;
  moving.source = source;
  moving.color = glm::vec3(1.0f, 0.55f, 0.15f);
  scene.meshes.push_back(moving);
  return scene;
}

Alignment::Alignment(const std::string& source, const std::string& target, align::Method method)
    : source_(scene::loadPointCloud(source)),
      target_(scene::loadPointCloud(target)),
      run_(source_.points, target_.points, target_.normals, optionsFor(method), render::cpuFloatPoser(source_.points)) {}

bool Alignment::step() { return run_.step(); }

math::RigidTransform Alignment::placement() const { return render::rigid(run_.result().transform); }

std::vector<std::string> Alignment::lines() const {
  const align::IcpResult& r = run_.result();
  const math::AxisAngle aa = math::toAxisAngle(r.transform.rotation);
  const math::Vec3& t = r.transform.translation;
  char text[3][160];
  std::snprintf(text[0], sizeof text[0], "align: iteration %d%s, rmse %.4g, fitness %.3f (N: next)", r.iterations,
                r.stopped.empty() ? "" : (" (" + r.stopped + ")").c_str(), r.rmse, r.fitness);
  std::snprintf(text[1], sizeof text[1], "  rotation [%+.3f %+.3f %+.3f] %.3f deg", aa.axis.x, aa.axis.y, aa.axis.z,
                math::degrees(aa.angle));
  std::snprintf(text[2], sizeof text[2], "  translation [%+.4g %+.4g %+.4g]", t.x, t.y, t.z);
  return {text[0], text[1], text[2]};
}

}  // namespace orbit::viewer
