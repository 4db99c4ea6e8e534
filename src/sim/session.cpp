#include "session.h"

#include "texture.h"

namespace bodynav::sim {

Result<std::unique_ptr<Session>> Session::create(const SessionSettings& s,
                                                 const std::vector<CameraModel>& nominal) {
  std::unique_ptr<Session> ss(new Session());
  ss->settings_ = s;
  auto path = findWorld(s.world);
  if (!path) return path.error();
  auto w = loadWorld(path.value());
  if (!w) return w.error();
  ss->world_ = std::make_unique<World>(std::move(w).value());
  if (s.route.empty()) {
    ss->route_ = &ss->world_->routes.front();
  } else {
    ss->route_ = ss->world_->route(s.route);
    if (!ss->route_)
      return makeError("world '" + ss->world_->name + "' has no route '" + s.route +
                       "' (routes: " + ss->world_->routeNames() + ")");
  }
  auto tex = buildTextures(*ss->world_, &ss->missing_);
  if (!tex) return tex.error();
  ss->renderer_ = std::make_unique<Renderer>(*ss->world_, std::move(tex).value());
  ss->nominal_ = nominal;
  ss->truth_ = drawRig(nominal, s.seed, s.perturbation);
  for (const auto& c : ss->truth_) ss->renderer_->addCamera(c);
  ss->sensor_ = std::make_unique<Sensor>(s.sensor, s.seed, nominal.size());
  if (ss->route_->kind == Route::Kind::Spin) {
    ss->pose.x_m = ss->route_->at.x;
    ss->pose.y_m = ss->route_->at.y;
  } else {
    ss->pose.x_m = ss->route_->points.front().x;
    ss->pose.y_m = ss->route_->points.front().y;
  }
  return ss;
}

}  // namespace bodynav::sim
