// The self-contained page of the 3D view (src/render/html_view.cpp) and its atomic write.
#include "ricciquad/viewer/html_view.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"
#include "ricciquad/render/scene_of.h"
#include "test_support.h"

namespace rq {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSceneOpen = "<script id=\"scene\" type=\"application/json\">";

/// The text of the page's scene element.
std::string scene_text(const std::string& page) {
  const std::size_t begin = page.find(kSceneOpen);
  if (begin == std::string::npos) return "";
  const std::size_t start = begin + std::string(kSceneOpen).size();
  return page.substr(start, page.find("</script>", start) - start);
}

/// The quad pipeline on a 2×2 square with cones of valence 5 and 3: a scene with every layer.
const Scene& square_quad_scene() {
  static const Scene scene = [] {
    const std::string path = test::temp_dir() + "/square.json";
    test::write_text(path, R"({"outer": {"polygon": [[0,0],[2,0],[2,2],[0,2]]}, "mesh_size": 0.1,
                               "cones": [{"position": [0.6, 1.0], "valence": 5}, {"position": [1.4, 1.0], "valence": 3}]})");
    const LoadedInput input = load_input(path);
    return scene_of(quad_pipeline(input, input.cones));
  }();
  return scene;
}

TEST(HtmlView, PageEmbedsTheSceneJsonWithThePipelinesCounts) {
  const Scene& s = square_quad_scene();
  ASSERT_FALSE(s.skeleton.empty());
  ASSERT_GT(s.quad_Q.rows(), 0);
  const std::string json = scene_text(html_view(s, SceneLayers{}));
  const nlohmann::json j = nlohmann::json::parse(json);
  EXPECT_EQ(j["surface"]["vertices"].size(), static_cast<std::size_t>(3 * s.V.rows()));
  EXPECT_EQ(j["surface"]["faces"].size(), static_cast<std::size_t>(3 * s.F.rows()));
  EXPECT_EQ(j["surface"]["uv"].size(), static_cast<std::size_t>(6 * s.F.rows()));
  EXPECT_EQ(j["cross_field"].size(), static_cast<std::size_t>(3 * s.F.rows()));
  EXPECT_EQ(j["cones"].size(), s.cones.size());
  EXPECT_EQ(j["skeleton"].size(), s.skeleton.size());
  EXPECT_EQ(j["quads"]["vertices"].size(), static_cast<std::size_t>(3 * s.quad_V.rows()));
  EXPECT_EQ(j["quads"]["faces"].size(), static_cast<std::size_t>(4 * s.quad_Q.rows()));
  EXPECT_EQ(json.find("NaN"), std::string::npos);
  EXPECT_EQ(json.find("Infinity"), std::string::npos);
}

TEST(HtmlView, PageInlinesTheBundledViewer) {
  const std::string_view script = html_viewer_script();
  EXPECT_GT(script.size(), 100000u);   // three.js alone is several hundred kilobytes minified
  EXPECT_NE(script.find("viewerReady"), std::string::npos);
  EXPECT_NE(script.find("Three.js Authors"), std::string::npos) << "the bundle keeps the three.js licence notice";
  const std::string page = html_view(square_quad_scene(), SceneLayers{});
  EXPECT_NE(page.find("<script>\n" + std::string(script) + "\n</script>"), std::string::npos);
  EXPECT_NE(page.find("<div id=\"panel\">"), std::string::npos);
}

TEST(HtmlView, PageIsSelfContained) {
  const std::string page = html_view(square_quad_scene(), SceneLayers{});
  const std::regex element_script("<script\\b", std::regex::icase);
  EXPECT_EQ(std::distance(std::sregex_iterator(page.begin(), page.end(), element_script), std::sregex_iterator()), 2);
  for (const char* reference : {" src=", " href=", "url(", "@import"}) EXPECT_EQ(page.find(reference), std::string::npos) << reference;
  // The only URL in the page is the XHTML namespace name three.js creates elements in; nothing is fetched.
  const std::regex url("https?://[^\"'\\s)]*", std::regex::icase);
  for (auto it = std::sregex_iterator(page.begin(), page.end(), url); it != std::sregex_iterator(); ++it)
    EXPECT_EQ(it->str(), "http://www.w3.org/1999/xhtml");
}

TEST(HtmlView, EveryLoadableSharedMeshGivesAPageWithItsCounts) {
  int pages = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    LoadedInput input;
    try {
      input = load_input(test::shared_mesh(name));
    } catch (const InputError&) {
      continue;   // the robustness meshes are refused by design (non-manifold, polygonal)
    }
    Scene s;
    s.V = input.V;
    s.F = input.F;
    const std::string json = scene_text(html_view(s, SceneLayers{}));
    const nlohmann::json j = nlohmann::json::parse(json);
    EXPECT_EQ(j["surface"]["vertices"].size(), static_cast<std::size_t>(3 * input.V.rows())) << name;
    EXPECT_EQ(j["surface"]["faces"].size(), static_cast<std::size_t>(3 * input.F.rows())) << name;
    EXPECT_EQ(json.find("NaN"), std::string::npos) << name;
    EXPECT_EQ(json.find("Infinity"), std::string::npos) << name;
    ++pages;
  }
  EXPECT_GE(pages, 10);
}

TEST(HtmlView, WriteIsTheWholePage) {
  const std::string path = test::temp_dir() + "/view.html";
  write_html_view(square_quad_scene(), SceneLayers{}, path);
  EXPECT_EQ(test::read_text(path), html_view(square_quad_scene(), SceneLayers{}));
}

TEST(HtmlView, FailedWriteLeavesThePreviousFileAndNoTemporary) {
  const std::string dir = test::temp_dir(), path = dir + "/view.html";
  write_html_view(square_quad_scene(), SceneLayers{}, path);
  const std::string before = test::read_text(path);
  Scene broken = square_quad_scene();
  broken.V(0, 0) = std::nan("");
  EXPECT_THROW(write_html_view(broken, SceneLayers{}, path), InputError);
  EXPECT_EQ(test::read_text(path), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(HtmlView, WriteIntoAMissingFolderIsAnInputError) {
  const std::string path = test::temp_dir() + "/no/such/folder/view.html";
  EXPECT_NE(test::input_error_message([&] { write_html_view(square_quad_scene(), SceneLayers{}, path); }).find("does not exist"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace rq
