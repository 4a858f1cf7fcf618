// The replay page in a real browser: headless Chromium opens it at a deep
// link and takes a screenshot; the ball, the robots and the timeline must be
// at the pixels their logged positions map to (the page's fixed layout,
// docs/viewer.md). Skipped, saying so, when Chromium is not installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/gzip.h"
#include "core/io.h"
#include "viewer/page.h"
#include "viewer/replay.h"
#include "viewer/test_logs_for_test.h"

namespace ka::viewer {
namespace {

// The browser: $KA_CHROMIUM, or chromium / chromium-browser on the PATH.
std::string FindChromium() {
  if (const char* env = std::getenv("KA_CHROMIUM"); env && *env) return env;
  const char* path = std::getenv("PATH");
  if (!path) return "";
  for (const std::string_view dir : SplitFields(path, ':'))
    for (const char* name : {"chromium", "chromium-browser"}) {
      const auto p = std::filesystem::path(dir) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
  return "";
}

// A decoded PNG (8-bit RGB or RGBA, not interlaced): what Chromium writes.
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> px;
  std::array<int, 3> At(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                          static_cast<std::size_t>(channels);
    return {px[i], px[i + 1], px[i + 2]};
  }
};

std::uint32_t Be32(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 2])) << 8) | static_cast<std::uint8_t>(s[at + 3]);
}

Result<Image> DecodePng(const std::string& file) {
  if (file.size() < 8 || file.compare(1, 3, "PNG") != 0) return Status::Error("not a PNG");
  Image img;
  std::string idat;
  int depth = 0, color = 0, interlace = 0;
  for (std::size_t at = 8; at + 8 <= file.size();) {
    const std::uint32_t len = Be32(file, at);
    const std::string type = file.substr(at + 4, 4);
    if (at + 12 + len > file.size()) return Status::Error("cut PNG chunk");
    if (type == "IHDR") {
      img.width = static_cast<int>(Be32(file, at + 8));
      img.height = static_cast<int>(Be32(file, at + 12));
      depth = static_cast<std::uint8_t>(file[at + 16]);
      color = static_cast<std::uint8_t>(file[at + 17]);
      interlace = static_cast<std::uint8_t>(file[at + 20]);
    }
    if (type == "IDAT") idat += file.substr(at + 8, len);
    at += 12 + len;
  }
  if (depth != 8 || (color != 2 && color != 6) || interlace != 0) return Status::Error("unsupported PNG");
  img.channels = color == 2 ? 3 : 4;
  auto raw = GzipDecompress(idat);  // a zlib stream
  if (!raw.ok()) return raw.status();
  const std::size_t stride = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.channels);
  if (raw->size() != (stride + 1) * static_cast<std::size_t>(img.height)) return Status::Error("bad PNG size");
  img.px.assign(stride * static_cast<std::size_t>(img.height), 0);
  // undo each row's filter
  const int bpp = img.channels;
  for (int y = 0; y < img.height; ++y) {
    const auto* in = reinterpret_cast<const std::uint8_t*>(raw->data()) + static_cast<std::size_t>(y) * (stride + 1);
    std::uint8_t* row = img.px.data() + static_cast<std::size_t>(y) * stride;
    const std::uint8_t* up = y > 0 ? row - stride : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(bpp) ? row[i - static_cast<std::size_t>(bpp)] : 0;
      const int b = up ? up[i] : 0;
      const int c = up && i >= static_cast<std::size_t>(bpp) ? up[i - static_cast<std::size_t>(bpp)] : 0;
      int pred = 0;
      switch (in[0]) {
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          pred = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
          break;
        }
        default: break;
      }
      row[i] = static_cast<std::uint8_t>(in[1 + i] + pred);
    }
  }
  return img;
}

bool Near(std::array<int, 3> got, std::array<int, 3> want, int tol = 40) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(got[k] - want[k]) > tol) return false;
  return true;
}
std::string Rgb(std::array<int, 3> c) {
  return "(" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + ")";
}

class PageInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = FindChromium();
    if (chromium_.empty())
      GTEST_SKIP() << "chromium is not installed (Debian: apt-get install chromium): the replay page is not "
                      "checked in a browser";
    dir_ = std::filesystem::temp_directory_path() / ("ka_page_browser_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    log_ = testing::MakeTestLog(100);
    auto r = DecodeMonitorLog(log_.text);
    ASSERT_TRUE(r.ok());
    auto b = ReadBeliefs(log_.beliefs, *r);
    ASSERT_TRUE(b.ok());
    page_ = (dir_ / "page.html").string();
    ASSERT_TRUE(WriteFileAtomic(page_, MakeReplayPage(*r, &*b, "browser test")).ok());
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
  }
  // The page at `fragment`, as the browser draws it (1280 x 760 CSS pixels, scale 1).
  Image Screenshot(const std::string& fragment) {
    const std::string png = (dir_ / "shot.png").string();
    std::filesystem::remove(png);
    const std::string cmd = "timeout 120 '" + chromium_ +
                            "' --headless --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1 "
                            "--window-size=1280,760 --user-data-dir='" + (dir_ / "profile").string() +
                            "' --screenshot='" + png + "' 'file://" + page_ + "#" + fragment + "' >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    auto file = ReadFile(png);
    EXPECT_TRUE(file.ok()) << "no screenshot: " << cmd;
    if (!file.ok()) return {};
    auto img = DecodePng(*file);
    EXPECT_TRUE(img.ok()) << img.status().message();
    return img.ok() ? *img : Image{};
  }

  std::string chromium_;
  std::filesystem::path dir_;
  testing::TestLog log_;
  std::string page_;
};

// The page's field view maps (x, y) to 480 + (x - mx) s, 320 - (y - my) s on
// its 960 x 640 canvas; its timeline fills 60..900 px at y 652..668 up to the time.
struct View {
  double x0, y0, x1, y1;
  int Px(double x) const { return static_cast<int>(std::lround(480 + (x - (x0 + x1) / 2) * Scale())); }
  int Py(double y) const { return static_cast<int>(std::lround(320 - (y - (y0 + y1) / 2) * Scale())); }
  double Scale() const { return std::min(960 / (x1 - x0), 640 / (y1 - y0)); }
};
constexpr std::array<int, 3> kBall = {0xff, 0x8c, 0x00}, kLeft = {0x2f, 0x6f, 0xe0}, kRight = {0xe0, 0x41, 0x2f},
                             kPlayed = {0x4a, 0x90, 0xd9}, kUnplayed = {0x55, 0x55, 0x55}, kGrass = {0x2e, 0x6b, 0x34};

void ExpectSceneAt(const Image& img, const View& v, const simspark::MonitorFrame& f, double t, double t1) {
  ASSERT_GE(img.width, 960);
  ASSERT_GE(img.height, 680);
  const auto check = [&](double x, double y, std::array<int, 3> want, const char* what) {
    const auto got = img.At(v.Px(x), v.Py(y));
    EXPECT_TRUE(Near(got, want)) << what << " at pixel " << v.Px(x) << "," << v.Py(y) << ": " << Rgb(got) << ", want "
                                 << Rgb(want);
  };
  check(f.ball_m.x, f.ball_m.y, kBall, "the ball");
  check(f.robots[0].pose.p.x, f.robots[0].pose.p.y, kLeft, "L1");
  check(f.robots[1].pose.p.x, f.robots[1].pose.p.y, kRight, "R1");
  // the timeline: played up to t, not beyond
  const int x = static_cast<int>(std::lround(60 + 840 * t / t1));
  EXPECT_TRUE(Near(img.At(x - 5, 660), kPlayed)) << "timeline before " << t << " s: " << Rgb(img.At(x - 5, 660));
  EXPECT_TRUE(Near(img.At(x + 5, 660), kUnplayed)) << "timeline after " << t << " s: " << Rgb(img.At(x + 5, 660));
}

TEST_F(PageInBrowser, FieldViewAtADeepLink) {
  // 2.00 s is frame 50; the whole field (21 x 14 m and 1 m around it)
  const Image img = Screenshot("t=2&agent=R1&view=field");
  ExpectSceneAt(img, {-11.5, -8, 11.5, 8}, log_.frames[50], 2.0, 3.96);
  const View v{-11.5, -8, 11.5, 8};
  EXPECT_TRUE(Near(img.At(v.Px(9), v.Py(-6)), kGrass)) << Rgb(img.At(v.Px(9), v.Py(-6)));
}

TEST_F(PageInBrowser, RegionViewByDefaultWithBeliefs) {
  // the keepaway region (-3..3) and 1.5 m around it; 3.2 s is frame 80
  const Image img = Screenshot("t=3.2");
  ExpectSceneAt(img, {-4.5, -4.5, 4.5, 4.5}, log_.frames[80], 3.2, 3.96);
}

}  // namespace
}  // namespace ka::viewer
