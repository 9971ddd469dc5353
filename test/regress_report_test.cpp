// The regression report in a real browser: headless Chromium (Debian's chromium package,
// which scripts/install-deps.sh installs) loads the page, every image must have loaded
// (naturalWidth > 0), the summary must count what results.json counts, and a screenshot of it
// must show something. Skipped, saying so, where Chromium is not installed.
#include <nlohmann/json.hpp>

#include <regex>
#include <set>

#include "cli_helpers.h"
#include "image/image.h"

namespace entropic::test {
namespace {

// Written into the page's DOM once it has loaded, for --dump-dom to show.
constexpr const char* kCheckScript = R"(<script>
window.addEventListener('load', () => {
  const images = Array.from(document.images);
  const loaded = images.filter(i => i.complete && i.naturalWidth > 0).length;
  const cell = id => document.getElementById(id).textContent;
  const out = document.createElement('pre');
  out.id = 'browser-check';
  out.textContent = 'images=' + images.length + ' loaded=' + loaded + ' cases=' +
      cell('summary-cases') + ' passed=' + cell('summary-passed') + ' failed=' +
      cell('summary-failed') + ' errors=' + cell('summary-errors');
  document.body.appendChild(out);
});
</script>
)";

std::string chromium() {
  return std::system("command -v chromium > /dev/null 2>&1") == 0 ? "chromium" : "";
}

// Runs headless Chromium with its own profile folder; stdout only (it logs to stderr).
std::string run_chromium(const fs::path& profile, const std::string& args) {
  // As root, Chromium refuses to start without --no-sandbox.
  const std::string cmd = "chromium --headless --disable-gpu --hide-scrollbars "
                          "--no-first-run --user-data-dir='" + profile.string() + "'" +
                          (geteuid() == 0 ? " --no-sandbox " : " ") + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  pclose(pipe);
  return out;
}

TEST_F(Cli, RegressReportInHeadlessChromium) {
  if (chromium().empty())
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs Debian's "
                    "chromium package): the report's browser check is skipped";
  unsetenv("CI");  // the references are made here, in a scratch folder
  write("sphere.pbrt", kSphereScene);
  write("suite.toml", R"(spp = 4
reference_render = { spp = 64 }
bounds = { psnr_p_min = 20 }

[[case]]
name = "good"
scene = "sphere.pbrt"
reference = "sphere.exr"

[[case]]
name = "adaptive"
scene = "sphere.pbrt"
reference = "sphere.exr"
sampler = "adaptive"
spp = 8
bounds = { psnr_p_min = 99 }

[[case]]
name = "missing"
scene = "sphere.pbrt"
reference = "none.exr"
)");
  ASSERT_EQ(run_in(dir_.string(), "regress suite.toml --update-references --only good").status, 0);
  const Result r = run_in(dir_.string(), "regress suite.toml --report report");
  ASSERT_EQ(r.status, 1) << r.output;  // one failed, one error

  std::ifstream json_file(dir_ / "report" / "results.json");
  const nlohmann::json json = nlohmann::json::parse(json_file);
  int expected_images = 0;  // reference, render, error map, and the spp map when adaptive
  for (const nlohmann::json& c : json["cases"])
    if (c["status"] != "error") expected_images += c["adaptive"].get<bool>() ? 4 : 3;
  EXPECT_EQ(expected_images, 7);

  std::ifstream page(dir_ / "report" / "index.html");
  std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  html.insert(html.rfind("</body>"), kCheckScript);
  write("report/check.html", html);
  const std::string dom = run_chromium(dir_ / "profile", "--virtual-time-budget=10000 --dump-dom "
                                       "'file://" + (dir_ / "report" / "check.html").string() + "'");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(
      "images=(\\d+) loaded=(\\d+) cases=(\\d+) passed=(\\d+) failed=(\\d+) errors=(\\d+)")))
      << dom.substr(0, 2000);
  EXPECT_EQ(std::stoi(m[1]), expected_images);
  EXPECT_EQ(std::stoi(m[2]), expected_images);  // every image loaded
  EXPECT_EQ(std::stoi(m[3]), json["summary"]["cases"].get<int>());
  EXPECT_EQ(std::stoi(m[4]), json["summary"]["passed"].get<int>());
  EXPECT_EQ(std::stoi(m[5]), json["summary"]["failed"].get<int>());
  EXPECT_EQ(std::stoi(m[6]), json["summary"]["errors"].get<int>());

  const fs::path shot = dir_ / "report.png";
  run_chromium(dir_ / "profile", "--window-size=900,1200 --screenshot='" + shot.string() +
                                     "' 'file://" + (dir_ / "report" / "index.html").string() + "'");
  ASSERT_TRUE(fs::exists(shot)) << "no screenshot";
  const Image picture = read_image(shot.string());
  EXPECT_EQ(picture.width(), 900);
  EXPECT_EQ(picture.height(), 1200);
  // A page with tables, images and heat maps has many colours; a blank or error page few.
  std::set<int> colours;
  for (int y = 0; y < picture.height(); y += 3)
    for (int x = 0; x < picture.width(); x += 3) {
      const RGB c = picture.rgb_at(x, y);
      colours.insert(int(to_display_8bit(c.r)) << 16 | int(to_display_8bit(c.g)) << 8 |
                     int(to_display_8bit(c.b)));
    }
  EXPECT_GT(colours.size(), 50u);
}

}  // namespace
}  // namespace entropic::test
