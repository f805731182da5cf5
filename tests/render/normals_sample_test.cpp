// The normals sample headless (samples/normals), 4 pictures at 64x64 with
// the sphere turned by 0, 5.625, 11.25 and 16.875 degrees (a quarter of a
// segment a picture). On the host: scene.h's
// sphere, each face's normal from its centroid (the cross product of two
// edges, turned away from the centre, 0.35 long) for the faces that face
// the eye, projected as the sample projects them; every normal pixel (red
// 255: the lines fade from (1, 0.75, 0.1) to (1, 1, 0.85), while the lit
// sphere's red is at most 0.3 and the background's 0.05) lies on one of
// those segments, and the segments reach past the sphere's silhouette
// (clip radius tan(asin(1 / 4.2)) / tan(20 deg), 21.5 pixels).
#include <cmath>

#include "render_fixture.h"
#include "scene.h"

namespace cgvk::test {
namespace {

using NormalsSample = SampleTest;

struct Segment {
  double x0, y0, x1, y1;  // pixels
};

double distance(const Segment& s, double x, double y) {
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((x - s.x0) * dx + (y - s.y0) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - (s.x0 + t * dx), y - (s.y0 + t * dy));
}

// The sample's frame `f` of 4: its segments in pixels of a size x size picture.
std::vector<Segment> segments(uint32_t f, uint32_t size) {
  const float pi = 3.14159265f, yaw = 2 * pi / 16 * float(f) / 4.0f, t = 25 * pi / 180;
  const float c = float(std::cos(yaw)), s = float(std::sin(yaw)), ct = float(std::cos(t)), st = float(std::sin(t));
  samples::Mat4 turn{c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1};
  samples::Mat4 tilt{1, 0, 0, 0, 0, ct, -st, 0, 0, st, ct, 0, 0, 0, 0, 1};
  samples::Mat4 back{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -4.2f, 0, 0, 0, 1};
  const samples::Mat4 mv = samples::mul(back, samples::mul(tilt, turn));
  const samples::Mat4 mvp = samples::mul(samples::perspective(40, 1, 1, 10), mv);
  const auto eye = samples::apply(samples::rigidInverse(mv), {0, 0, 0});
  auto project = [&](const std::array<double, 3>& p, double* px, double* py) {
    double clip[4];
    for (int r = 0; r < 4; ++r)
      clip[r] = mvp[size_t(4 * r)] * p[0] + mvp[size_t(4 * r + 1)] * p[1] + mvp[size_t(4 * r + 2)] * p[2] +
                mvp[size_t(4 * r + 3)];
    *px = (clip[0] / clip[3] + 1) / 2 * size;
    *py = (1 - clip[1] / clip[3]) / 2 * size;
  };
  std::vector<float> pos;
  std::vector<uint32_t> idx;
  samples::sphere(12, 16, pos, idx);
  std::vector<Segment> out;
  for (size_t i = 0; i < idx.size(); i += 3) {
    std::array<double, 3> v[3];
    for (size_t k = 0; k < 3; ++k)
      for (size_t j = 0; j < 3; ++j) v[k][j] = pos[3 * idx[i + k] + j];
    const std::array<double, 3> e1{v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
    const std::array<double, 3> e2{v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
    std::array<double, 3> n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len * len <= 1e-12) continue;
    std::array<double, 3> centre{};
    for (size_t j = 0; j < 3; ++j) centre[j] = (v[0][j] + v[1][j] + v[2][j]) / 3;
    double outward = 0, facing = 0;
    for (size_t j = 0; j < 3; ++j) {
      n[j] /= len;
      outward += n[j] * centre[j];
    }
    if (outward < 0)
      for (double& k : n) k = -k;
    for (size_t j = 0; j < 3; ++j) facing += n[j] * (eye[j] - centre[j]);
    if (facing <= 0) continue;
    Segment seg{};
    project(centre, &seg.x0, &seg.y0);
    project({centre[0] + 0.35 * n[0], centre[1] + 0.35 * n[1], centre[2] + 0.35 * n[2]}, &seg.x1, &seg.y1);
    out.push_back(seg);
  }
  return out;
}

TEST_F(NormalsSample, NormalsLieWhereTheHostProjectsThem) {
  ASSERT_EQ(runSample("cgvk_normals", "--size 64 --frames 4 --validation"), 0);
  Image strip = Image::load(out + "/strip.png");
  ASSERT_EQ(strip.width(), 256u);
  for (uint32_t f = 0; f < 4; ++f) {
    const std::vector<Segment> segs = segments(f, 64);
    ASSERT_GT(segs.size(), 100u);
    uint32_t lines = 0, beyond = 0, sphere = 0;
    for (uint32_t y = 0; y < 64; ++y)
      for (uint32_t x = 0; x < 64; ++x) {
        const std::array<uint8_t, 4> p = strip.pixel8(f * 64 + x, y);
        const double cx = x + 0.5, cy = y + 0.5;
        if (p[0] < 250) {
          sphere += p[2] > p[0] + 20;  // the lit sphere: blue over red
          continue;
        }
        ++lines;
        double nearest = 1e9;
        for (const Segment& s : segs) nearest = std::min(nearest, distance(s, cx, cy));
        ASSERT_LE(nearest, 1.0) << "frame " << f << ", pixel " << x << "," << y << " is on no normal";
        EXPECT_GE(p[1], 185) << "frame " << f << ", pixel " << x << "," << y;  // 0.75 .. 1 green
        beyond += std::hypot(cx - 32, cy - 32) > 21.54 + 1;
      }
    EXPECT_GT(lines, 150u) << "frame " << f;
    EXPECT_GT(beyond, 20u) << "frame " << f;
    EXPECT_GT(sphere, 600u) << "frame " << f;
  }
  EXPECT_EQ(strip.pixel8(0, 0), (std::array<uint8_t, 4>{13, 13, 20, 255}));
}

}  // namespace
}  // namespace cgvk::test
