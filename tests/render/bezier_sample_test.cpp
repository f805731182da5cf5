// The Bezier sample headless (samples/bezier), 4 pictures at 64x64 with
// tessellation levels 1, 16^(1/3), 16^(2/3) and 16. Worked out on the host:
// the bicubic patch of the sample's control points (x = -1 + 2i/3,
// y = -1 + 2j/3, heights kHeights), evaluated with the Bernstein
// polynomials at 400 x 400 points (u, v) and projected with the sample's
// camera (gluPerspective(40, 1, 1, 10) times the view 3.6 away, tilted back
// 50 degrees about x), covers a set of pixels; at level 16 the drawn
// picture covers the same set but for pixels beside its border (a pixel
// whose neighbours the host finds both covered and not). At level 1 the
// tessellator makes only the patch's corners, a flat quad: the projection
// of the square z = 0, which the host covers the same way. Every lit pixel
// is Kd (0.95, 0.6, 0.25) times 0.2 + 0.8 |N.L|, so its channels keep Kd's
// ratios; the flat quad's 4 corners light it almost evenly (k within 0.1
// of one value over the quad), the curved patch's slopes do not.
#include <cmath>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using BezierSample = SampleTest;

// samples/bezier/bezier.cpp's heights, row j (v) by column i (u).
constexpr double kHeights[4][4] = {{0, 0, 0, 0}, {0, 2.2, -1.8, 0}, {0, -1.8, 2.2, 0}, {0, 0, 0, 0}};
constexpr uint32_t kSize = 64;

double bernstein(int i, double t) {
  const double s = 1 - t;
  const double b[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
  return b[i];
}

// Clip-space x, y, w of object point (x, y, z) through the sample's camera.
std::array<double, 3> project(double x, double y, double z) {
  const double a = -50 * M_PI / 180, c = std::cos(a), s = std::sin(a);
  const double ey = c * y - s * z, ez = s * y + c * z - 3.6;  // eye space (x unchanged)
  const double f = 1 / std::tan(20 * M_PI / 180);
  return {f * x, f * ey, -ez};
}

// The pixels the points (u, v) of the patch land in, or of the flat square
// when `flat`.
std::vector<bool> covered(bool flat) {
  std::vector<bool> hit(kSize * kSize, false);
  const int n = 400;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      const double u = double(a) / n, v = double(b) / n;
      double z = 0;
      for (int j = 0; j < 4 && !flat; ++j)
        for (int i = 0; i < 4; ++i) z += bernstein(i, u) * bernstein(j, v) * kHeights[j][i];
      auto [cx, cy, w] = project(-1 + 2 * u, -1 + 2 * v, z);
      const double px = (cx / w + 1) / 2 * kSize, py = (1 - cy / w) / 2 * kSize;
      if (px >= 0 && py >= 0 && px < kSize && py < kSize) hit[size_t(py) * kSize + size_t(px)] = true;
    }
  return hit;
}

// Whether the host's coverage changes within a pixel of (x, y).
bool border(const std::vector<bool>& hit, uint32_t x, uint32_t y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = int(x) + dx, ny = int(y) + dy;
      const bool other = nx >= 0 && ny >= 0 && nx < int(kSize) && ny < int(kSize) && hit[size_t(ny) * kSize + size_t(nx)];
      if (other != hit[y * kSize + x]) return true;
    }
  return false;
}

TEST_F(BezierSample, ThePatchCoversWhatTheHostEvaluates) {
  ASSERT_EQ(runSample("cgvk_bezier", "--size 64 --frames 4 --validation"), 0);
  Image strip = Image::load(out + "/strip.png");
  ASSERT_EQ(strip.width(), 4 * kSize);
  const std::array<uint8_t, 4> background{13, 13, 20, 255};  // (0.05, 0.05, 0.08)
  const std::vector<bool> curved = covered(false), flat = covered(true);
  for (uint32_t f : {0u, 3u}) {
    const std::vector<bool>& want = f == 0 ? flat : curved;
    uint32_t lit = 0, compared = 0;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const std::array<uint8_t, 4> p = strip.pixel8(f * kSize + x, y);
        const bool drawn = p != background;
        lit += drawn;
        if (drawn) {
          // Kd times k, k in 0.2 .. 1, rounded to 8 bits.
          const double k = p[0] / (0.95 * 255);
          ASSERT_GE(k, 0.2 - 0.01) << "frame " << f << ", pixel " << x << "," << y;
          ASSERT_LE(k, 1.0 + 0.01) << "frame " << f << ", pixel " << x << "," << y;
          ASSERT_NEAR(p[1], 0.6 * 255 * k, 1.5) << "frame " << f << ", pixel " << x << "," << y;
          ASSERT_NEAR(p[2], 0.25 * 255 * k, 1.5) << "frame " << f << ", pixel " << x << "," << y;
        }
        if (border(want, x, y)) continue;
        ++compared;
        ASSERT_EQ(drawn, bool(want[y * kSize + x])) << "frame " << f << ", pixel " << x << "," << y;
      }
    EXPECT_GT(lit, 600u) << "frame " << f;
    EXPECT_GT(compared, 3000u) << "frame " << f;
  }
  // The flat quad's shading spans little; the curved patch's a lot.
  for (uint32_t f : {0u, 3u}) {
    double lo = 1, hi = 0;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const std::array<uint8_t, 4> p = strip.pixel8(f * kSize + x, y);
        if (p == background) continue;
        lo = std::min(lo, p[0] / (0.95 * 255));
        hi = std::max(hi, p[0] / (0.95 * 255));
      }
    if (f == 0) EXPECT_LT(hi - lo, 0.1);
    else EXPECT_GT(hi - lo, 0.5);
  }
}

}  // namespace
}  // namespace cgvk::test
