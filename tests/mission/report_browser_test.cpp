// The mission report as a browser draws it (issue 17): report.html opened in Chromium
// (Debian's chromium-headless-shell) must draw each figure as its PNG shows it. The panels'
// frames are found in the browser's screenshot of each inlined SVG and in the PNG gnuplot
// drew from the same script, and their aspect ratios compared.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "airground/mission/mission_report.h"
#include "airground/mission/mission_runner.h"
#include "airground/mission/twin_camera.h"
#include "default_world.h"
#include "process_temp_dir.h"

namespace airground::mission {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBrowser = "chromium-headless-shell";
constexpr const char* kBrowserFlags = " --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1"
                                      " --window-size=1200,4000 ";

// Standard output of a shell command; a program (not a shell builtin) is bounded in time.
std::string output(const std::string& command, bool bounded = true) {
  std::string text;
  FILE* pipe = popen(((bounded ? "timeout 120 " : "") + command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return text;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) text.append(buffer, n);
  pclose(pipe);
  return text;
}

// The bounding boxes of the plot frames: dark connected components at least a third of the
// image wide, the `count` largest, top to bottom.
std::vector<cv::Rect> plotFrames(const cv::Mat& bgr, std::size_t count) {
  cv::Mat grey, dark, labels, stats, centroids;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, dark, 100, 255, cv::THRESH_BINARY_INV);
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8);
  std::vector<cv::Rect> frames;
  for (int i = 1; i < n; ++i) {
    const cv::Rect r(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                     stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    if (r.width * 3 >= bgr.cols && r.height >= 3) frames.push_back(r);
  }
  std::sort(frames.begin(), frames.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.area() > b.area(); });
  if (frames.size() > count) frames.resize(count);
  std::sort(frames.begin(), frames.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.y < b.y; });
  return frames;
}

TEST(MissionReportInABrowser, DrawsEachFigureWithThePanelsOfItsPng) {
  ASSERT_FALSE(output(std::string("command -v ") + kBrowser, false).empty())
      << kBrowser << " is not installed (scripts/install-deps.sh installs it)";
  // A real run: 25 s of take-off and coverage, whose x (0-3.6 m) and t (0-25 s) ranges
  // differ as the full mission's do.
  World world = test::defaultWorld();
  world.mission.time_limit = 25.0;
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok());
  auto result = runMission(world, {}, std::move(*camera));
  ASSERT_TRUE(result.ok()) << result.error().message;
  const fs::path dir = airground::test::uniqueTempDir("report_browser");
  const Status written = writeMissionReport(dir.string(), result->record, world, result->summary);
  ASSERT_TRUE(written.ok()) << written.error().message;

  // The page as it is, plus a script that writes where the browser laid each SVG out.
  std::stringstream html;
  html << std::ifstream(dir / "report.html").rdbuf();
  std::string probe = html.str();
  const std::string script =
      "<script>document.body.setAttribute('data-svg', JSON.stringify(Array.from(document.querySelectorAll('svg'))"
      ".map(s => { const r = s.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })));</script>";
  probe.insert(probe.rfind("</body>"), script);
  std::ofstream(dir / "probe.html") << probe;
  const std::string url = "file://" + (dir / "probe.html").string();
  // Its own profile in the test's folder: no dependence on HOME, nothing left behind.
  const std::string flags = std::string(kBrowserFlags) + "--user-data-dir=" + (dir / "chromium-profile").string() + " ";
  const std::string dom = output(std::string(kBrowser) + flags + "--dump-dom " + url);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("data-svg=\"\\[(.*?)\\]\""))) << "no layout from " << kBrowser;
  std::vector<cv::Rect> boxes;
  const std::string list = m[1];
  const std::regex box("\\[([-0-9.]+),([-0-9.]+),([-0-9.]+),([-0-9.]+)\\]");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), box); it != std::sregex_iterator(); ++it)
    boxes.emplace_back(cvRound(std::stod((*it)[1])), cvRound(std::stod((*it)[2])), cvRound(std::stod((*it)[3])),
                       cvRound(std::stod((*it)[4])));
  ASSERT_EQ(boxes.size(), 2u) << list;
  const fs::path shot = dir / "screenshot.png";
  output(std::string(kBrowser) + flags + "--screenshot=" + shot.string() + " " + url);
  const cv::Mat page = cv::imread(shot.string());
  ASSERT_FALSE(page.empty()) << "no screenshot from " << kBrowser;

  const std::pair<const char*, std::size_t> figures[] = {{"uav_xyz.png", 3}, {"top_view.png", 1}};
  for (std::size_t f = 0; f < 2; ++f) {
    const cv::Rect in_page = boxes[f] & cv::Rect(0, 0, page.cols, page.rows);
    ASSERT_GT(in_page.area(), 0) << figures[f].first << " is not on the screenshot";
    const std::vector<cv::Rect> drawn = plotFrames(page(in_page), figures[f].second);
    const std::vector<cv::Rect> plotted = plotFrames(cv::imread((dir / figures[f].first).string()), figures[f].second);
    ASSERT_EQ(plotted.size(), figures[f].second) << figures[f].first;
    ASSERT_EQ(drawn.size(), plotted.size()) << figures[f].first;
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      const double drawn_ratio = double(drawn[k].width) / drawn[k].height;
      const double png_ratio = double(plotted[k].width) / plotted[k].height;
      EXPECT_NEAR(drawn_ratio / png_ratio, 1.0, 0.1)
          << figures[f].first << " panel " << k << ": drawn " << drawn[k] << ", in the PNG " << plotted[k];
    }
  }
}

}  // namespace
}  // namespace airground::mission
