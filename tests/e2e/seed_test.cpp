// The seed article's programs, C6E3v_keyFrame and C6E4v_litKeyFrame, from
// Cg source through cgvk-run on lavapipe (validation layer on), every
// output compared with the article's formulas evaluated on the CPU in
// double precision.
//
// Tolerance: 1e-5 relative (absolute below 1) for computed outputs, 1e-6
// for pass-through ones (only the inputs' rounding to float). The float
// arithmetic is a handful of correctly rounded operations plus normalize and
// pow, which carry a few ULP each (Vulkan spec, "Precision and Operation of
// SPIR-V Instructions"); pow scales its argument's error by the specular
// exponent, 16 here. Measured: at most 6e-7 on lavapipe and on an H100.
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>

#include "runtime/support.h"
#include "support/device.h"

namespace cgvk {
namespace {

using namespace cgvk::test;
using json = nlohmann::json;
using Vec3 = std::array<double, 3>;

const std::string kRun = binPath("cgvk-run");
const std::string kSamples = sourcePath("samples/keyframe/");

struct RunResult {
  int status = -1;
  json output;
  std::string errors;
};

// Runs cgvk-run on `source` with `job`; stdout is parsed as JSON when the
// run succeeds.
RunResult cgvkRun(const std::string& source, const std::string& entry, const json& job) {
  TempDir dir("seed");
  ToolRun run = runTool(kRun + " " + source + " -entry " + entry + " --validation --job " + dir.write("job.json", job.dump()));
  RunResult r;
  r.status = run.status;
  r.errors = run.err;
  if (r.status == 0) r.output = json::parse(run.out, nullptr, false);
  return r;
}

// A perspective-like projection, not symmetric, so a transposed upload or a
// swapped mul() shows.
const double kProjection[4][4] = {{1.3, 0.2, -0.1, 0.4}, {0.05, 1.7, 0.3, -0.2}, {0.1, -0.05, -1.02, -0.2}, {0.02, 0.01, -1, 0.1}};
const double kBlend = 0.53;
const std::vector<Vec3> kPositionA = {{0, 0, 0}, {1, 2, 3}, {-1, 0.5, 2}, {4, -3, -6}, {0.25, 0.75, -1.5}, {2, 2, -2}};
const std::vector<Vec3> kPositionB = {{1, 1, 1}, {-2, 0, 1}, {3, 2.5, -4}, {0, 0, -1}, {10, -10, 5}, {2.5, 1, -3}};
const std::vector<Vec3> kNormalA = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0.6, 0.8, 0}, {-1, 1, 1}, {0, -1, 0.2}};
const std::vector<Vec3> kNormalB = {{0, 1, 1}, {1, 1, 0}, {0, 0, -1}, {0, 0.8, 0.6}, {1, 1, 1}, {0.3, -1, 0}};
const std::vector<std::array<double, 2>> kTexCoord = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.25}, {0.125, 0.875}};
const std::vector<std::array<double, 4>> kColor = {{1, 0, 0, 1}, {0, 1, 0, 0.5}, {0, 0, 1, 0.25}, {0.1, 0.2, 0.3, 0.4}, {1, 1, 1, 0}, {0.5, 0.5, 0.5, 0.5}};
const Vec3 kEye = {0, 0, 5}, kLightPosition = {3, 4, 2};
const std::array<double, 4> kLightColor = {0.9, 0.8, 0.7, 1};
const double kSpecularExponent = 16, kAmbient = 0.1;

Vec3 lerp(const Vec3& a, const Vec3& b, double w) { return {a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 normalize(const Vec3& a) {
  double l = std::sqrt(dot(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}

// mul(modelViewProj, float4(position, 1)): rows of the matrix dotted with
// the column vector.
std::vector<double> clipPosition(const Vec3& p) {
  std::vector<double> out;
  for (const auto& row : kProjection) out.push_back(row[0] * p[0] + row[1] * p[1] + row[2] * p[2] + row[3]);
  return out;
}

// computeLighting from Example 6-4.
std::vector<double> lighting(const Vec3& position, const Vec3& normal) {
  Vec3 l = normalize(sub(kLightPosition, position));
  Vec3 e = normalize(sub(kEye, position));
  Vec3 h = normalize(add(l, e));
  double diffuse = std::max(0.0, dot(l, normal));
  double specular = std::pow(std::max(0.0, dot(h, normal)), kSpecularExponent);
  std::vector<double> out;
  for (double c : kLightColor) out.push_back(c * (kAmbient + diffuse + specular));
  return out;
}

json rows(const auto& list) {
  json out = json::array();
  for (const auto& v : list) out.push_back(json(std::vector<double>(v.begin(), v.end())));
  return out;
}

json projectionJson() {
  json m = json::array();
  for (const auto& row : kProjection) m.push_back(json(std::vector<double>(row, row + 4)));
  return m;
}

// The output named `name`, after checking its semantic and type.
const json& output(const json& doc, const std::string& name, const std::string& semantic, const std::string& type) {
  static const json none;
  for (const json& o : doc["outputs"]) {
    if (o["name"] != name) continue;
    EXPECT_EQ(o["semantic"], semantic) << name;
    EXPECT_EQ(o["type"], type) << name;
    return o["values"];
  }
  ADD_FAILURE() << "no output '" << name << "' in " << doc.dump();
  return none;
}

void expectValues(const json& values, const std::vector<std::vector<double>>& want, double tolerance, const std::string& what) {
  ASSERT_TRUE(values.is_array()) << what;
  ASSERT_EQ(values.size(), want.size()) << what;
  for (size_t v = 0; v < want.size(); ++v) {
    ASSERT_EQ(values[v].size(), want[v].size()) << what << " vertex " << v;
    for (size_t k = 0; k < want[v].size(); ++k)
      EXPECT_NEAR(values[v][k].get<double>(), want[v][k], tolerance * std::max(1.0, std::fabs(want[v][k])))
          << what << " vertex " << v << " component " << k;
  }
}

TEST(Seed, KeyFrameMatchesTheArticle) {
  json job = {{"uniforms", {{"keyFrameBlend", kBlend}, {"modelViewProj", projectionJson()}}},
              {"inputs", {{"POSITION", rows(kPositionA)}, {"TEXCOORD1", rows(kPositionB)}, {"COLOR", rows(kColor)}, {"texCoord", rows(kTexCoord)}}}};
  RunResult r = cgvkRun(kSamples + "C6E3v_keyFrame.cg", "C6E3v_keyFrame", job);
  ASSERT_EQ(r.status, 0) << r.errors;
  ASSERT_TRUE(r.output.is_object()) << "stdout is not JSON";
  EXPECT_EQ(r.output["device"].get<std::string>(), test::testDeviceInfo().name);
  EXPECT_EQ(r.output["outputs"].size(), 3u) << "every output is reported, and only those";
  std::vector<std::vector<double>> position, tex, color;
  for (size_t v = 0; v < kPositionA.size(); ++v) {
    position.push_back(clipPosition(lerp(kPositionA[v], kPositionB[v], kBlend)));
    tex.emplace_back(kTexCoord[v].begin(), kTexCoord[v].end());
    color.emplace_back(kColor[v].begin(), kColor[v].end());
  }
  expectValues(output(r.output, "oPosition", "POSITION", "float4"), position, 1e-5, "oPosition");
  expectValues(output(r.output, "oTexCoord", "TEXCOORD0", "float2"), tex, 1e-6, "oTexCoord");
  expectValues(output(r.output, "oColor", "COLOR0", "float4"), color, 1e-6, "oColor");
}

json litJob() {
  return {{"uniforms",
           {{"keyFrameBlend", kBlend},
            {"modelViewProj", projectionJson()},
            {"light",
             {{"eyePosition", kEye},
              {"lightPosition", kLightPosition},
              {"lightColor", kLightColor},
              {"specularExponent", kSpecularExponent},
              {"ambient", kAmbient}}}}},
          {"inputs",
           {{"POSITION", rows(kPositionA)},
            {"NORMAL", rows(kNormalA)},
            {"positionB", rows(kPositionB)},
            {"TEXCOORD2", rows(kNormalB)},
            {"TEXCOORD0", rows(kTexCoord)}}}};
}

TEST(Seed, LitKeyFrameMatchesTheArticle) {
  RunResult r = cgvkRun(kSamples + "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", litJob());
  ASSERT_EQ(r.status, 0) << r.errors;
  ASSERT_TRUE(r.output.is_object()) << "stdout is not JSON";
  EXPECT_EQ(r.output["outputs"].size(), 3u) << "every output is reported, and only those";
  std::vector<std::vector<double>> position, tex, color;
  for (size_t v = 0; v < kPositionA.size(); ++v) {
    Vec3 p = lerp(kPositionA[v], kPositionB[v], kBlend);
    Vec3 n = normalize(lerp(kNormalA[v], kNormalB[v], kBlend));
    position.push_back(clipPosition(p));
    tex.emplace_back(kTexCoord[v].begin(), kTexCoord[v].end());
    color.push_back(lighting(p, n));
  }
  expectValues(output(r.output, "oPosition", "POSITION", "float4"), position, 1e-5, "oPosition");
  expectValues(output(r.output, "oTexCoord", "TEXCOORD0", "float2"), tex, 1e-6, "oTexCoord");
  expectValues(output(r.output, "color", "COLOR0", "float4"), color, 1e-5, "color");
}

TEST(Seed, BadJobsGetOneMessageAndExitTwo) {
  const std::string lit = kSamples + "C6E4v_litKeyFrame.cg";
  json job = litJob();
  job["uniforms"]["light"]["eyePosition"] = {0, 0};
  RunResult r = cgvkRun(lit, "C6E4v_litKeyFrame", job);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.errors.find("job.json: uniform 'light.eyePosition' expects 3 numbers, got 2\n"), std::string::npos) << r.errors;
  EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;

  job = litJob();
  job["inputs"].erase("TEXCOORD2");
  r = cgvkRun(lit, "C6E4v_litKeyFrame", job);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.errors.find("missing input: normalB (TEXCOORD2, float3)"), std::string::npos) << r.errors;

  job = litJob();
  job["uniforms"]["lightColour"] = 1;
  r = cgvkRun(lit, "C6E4v_litKeyFrame", job);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.errors.find("unknown uniform 'lightColour'"), std::string::npos) << r.errors;

  job = litJob();
  job["inputs"]["NORMAL"].erase(0);
  r = cgvkRun(lit, "C6E4v_litKeyFrame", job);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.errors.find("input 'NORMAL' has 5"), std::string::npos) << r.errors;
}

TEST(Seed, CompileErrorsPrintCgcDiagnosticsAndExitOne) {
  TempDir dir("seed");
  std::string source =
      dir.write("undefined.cg", "void main(float4 p : POSITION,\n          out float4 o : POSITION)\n{\n  o = q;\n}\n");
  RunResult r = cgvkRun(source, "main", json::object());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.errors.find("undefined.cg(4) : error C1008"), std::string::npos) << r.errors;
}

}  // namespace
}  // namespace cgvk
