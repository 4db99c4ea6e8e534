#include "plan.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace bodynav::sim {

Status drawPlan(const World& w, const std::vector<PlanPath>& paths,
                const std::vector<PlanMarker>& markers, const std::string& png_path,
                int max_side_px) {
  const double margin_m = 1.5;
  const double wm = w.max.x - w.min.x + 2 * margin_m, hm = w.max.y - w.min.y + 2 * margin_m;
  const double scale = std::min(60.0, max_side_px / std::max(wm, hm));  // px per metre
  const int W = static_cast<int>(wm * scale) + 1, H = static_cast<int>(hm * scale) + 40;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(250, 250, 250));
  auto P = [&](Vec2 p) {
    return cv::Point(static_cast<int>((p.x - w.min.x + margin_m) * scale),
                     static_cast<int>((w.max.y + margin_m - p.y) * scale));
  };
  for (const auto& s : w.walls) {
    const bool low = s.height_m < w.ceiling_height_m - 1e-3;
    cv::line(img, P(s.a), P(s.b), low ? cv::Scalar(150, 150, 150) : cv::Scalar(30, 30, 30),
             low ? 1 : 2, cv::LINE_AA);
  }
  for (const auto& path : paths) {
    std::vector<cv::Point> pts;
    for (const auto& p : path.points) pts.push_back(P(p));
    if (pts.size() >= 2)
      cv::polylines(img, pts, false, cv::Scalar(path.b, path.g, path.r), path.thickness,
                    cv::LINE_AA);
    if (!pts.empty()) {
      cv::circle(img, pts.front(), 5, cv::Scalar(path.b, path.g, path.r), cv::FILLED, cv::LINE_AA);
      if (!path.label.empty())
        cv::putText(img, path.label, pts.front() + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    cv::Scalar(path.b, path.g, path.r), 1, cv::LINE_AA);
    }
  }
  for (const auto& m : markers) {
    cv::drawMarker(img, P(m.at), cv::Scalar(m.b, m.g, m.r), cv::MARKER_DIAMOND, 10, 2);
    cv::putText(img, m.label, P(m.at) + cv::Point(7, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(m.b, m.g, m.r), 1, cv::LINE_AA);
  }
  // Scale bar: 5 m.
  const int bar = static_cast<int>(5 * scale);
  cv::line(img, cv::Point(10, H - 15), cv::Point(10 + bar, H - 15), cv::Scalar(0, 0, 0), 2);
  cv::putText(img, "5 m   " + w.name, cv::Point(14 + bar, H - 10), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  try {
    if (!cv::imwrite(png_path, img)) return makeError(png_path + ": cannot write");
  } catch (const cv::Exception& e) {
    return makeError(png_path + ": cannot write: " + e.what());
  }
  return {};
}

}  // namespace bodynav::sim
