// rostest client (test/trainer/rviz.test): `roslaunch gail_vr train.launch rviz:=true` opens rviz
// with config/rviz/sim.rviz and rviz draws env 0 of the training session. The screen of a private
// Xvfb is captured with xwd and the pixels with the hopper's body colour are counted: the rviz
// config that left no room for the 3D view (all panels in the left dock) gave 0 of them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "trainer_test_util.h"

using namespace gail_vr;

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<uint32_t> rgb;  // 0xRRGGBB, row-major
};

uint32_t bigEndian32(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

// An xwd dump (X Window Dump, XWDFile.h: a header of 25 big-endian 32-bit fields, the window
// name, the colormap, then the pixels) of a 24- or 32-bit TrueColor ZPixmap; "" on success.
std::string readXwd(const std::string& path, Image& img) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (d.size() < 100) return path + ": " + std::to_string(d.size()) + " bytes, not an xwd dump";
  uint32_t h[25];
  for (int k = 0; k < 25; ++k) h[k] = bigEndian32(d.data() + 4 * k);
  const uint32_t header_size = h[0], format = h[2], width = h[4], height = h[5], byte_order = h[7], bpp = h[11],
                 bytes_per_line = h[12], red_mask = h[14], green_mask = h[15], blue_mask = h[16], ncolors = h[19];
  if (h[1] != 7 || format != 2 || (bpp != 24 && bpp != 32))
    return path + ": xwd version " + std::to_string(h[1]) + ", format " + std::to_string(format) + ", " +
           std::to_string(bpp) + " bits per pixel (expected 7, 2 = ZPixmap, 24 or 32)";
  const size_t bytes = bpp / 8;
  const size_t start = size_t(header_size) + 12 * size_t(ncolors);
  if (d.size() < start + size_t(bytes_per_line) * height) return path + ": truncated xwd dump";
  auto shiftOf = [](uint32_t mask) {
    int s = 0;
    while (mask && !(mask & 1)) mask >>= 1, ++s;
    return s;
  };
  const int red_shift = shiftOf(red_mask), green_shift = shiftOf(green_mask), blue_shift = shiftOf(blue_mask);
  img.width = int(width);
  img.height = int(height);
  img.rgb.resize(size_t(width) * height);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const unsigned char* p = d.data() + start + size_t(y) * bytes_per_line + bytes * x;
      uint32_t v = 0;
      for (size_t k = 0; k < bytes; ++k) v |= uint32_t(p[k]) << (8 * (byte_order ? bytes - 1 - k : k));
      const uint32_t r = (v & red_mask) >> red_shift, g = (v & green_mask) >> green_shift,
                     b = (v & blue_mask) >> blue_shift;
      img.rgb[size_t(y) * width + x] = r << 16 | g << 8 | b;
    }
  return {};
}

// Pixels of the hopper's body material (rgba 0.8 0.6 0.4 in models/hopper.xml) under rviz's
// lighting: shading scales the channels alike, so the ratios G/R = 0.75 and B/R = 0.5 stay. The
// floor (0.8 0.9 0.8, greenish) and rviz's grey and blue widgets are far from them.
int bodyPixels(const Image& img) {
  int n = 0;
  for (uint32_t c : img.rgb) {
    const double r = c >> 16, g = (c >> 8) & 0xff, b = c & 0xff;
    n += r >= 60 && std::abs(g / r - 0.75) < 0.08 && std::abs(b / r - 0.5) < 0.1;
  }
  return n;
}

}  // namespace

TEST(Rviz, TrainLaunchShowsTheHopperOfTheSession) {
  test::TempDir dir("gail_vr_test_rviz");
  // A free display number, and an X server on it with GLX (software rendering, no GPU here).
  int display = 90 + int(getpid() % 400);
  auto socket = [&] { return "/tmp/.X11-unix/X" + std::to_string(display); };
  while (test::fileExists(socket()) || test::fileExists("/tmp/.X" + std::to_string(display) + "-lock")) ++display;
  const std::string name = ":" + std::to_string(display);
  test::ChildProcess xvfb(
      {"/usr/bin/Xvfb", name, "-screen", "0", "1280x1024x24", "-nolisten", "tcp", "+extension", "GLX"},
      dir / "xvfb.log");
  ASSERT_TRUE(test::waitUntil([&] { return test::fileExists(socket()) || !xvfb.running(); }, 20)) << xvfb.describe();
  ASSERT_TRUE(xvfb.running()) << xvfb.describe();
  setenv("DISPLAY", name.c_str(), 1);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);

  // The session runs until the test stops it; rviz is part of the launch file.
  test::ChildProcess launch(
      {"/usr/bin/python3", "/usr/bin/roslaunch", std::string(GAIL_VR_SOURCE_DIR) + "/launch/train.launch",
       "task:=hopper", "rviz:=true", "num_envs:=2", "total_env_steps:=100000000", "output_dir:=" + dir.path() + "/run"},
      dir / "roslaunch.log", 20);
  const std::string shot = dir / "screen.xwd";
  Image img;
  std::string problem = "no screen captured";
  int pixels = 0;
  const bool drawn = test::waitUntil(
      [&] {
        test::ChildProcess xwd({"/usr/bin/xwd", "-root", "-silent", "-display", name, "-out", shot}, dir / "xwd.log");
        if (!xwd.wait(20) || xwd.status() != 0) return !launch.running();
        problem = readXwd(shot, img);
        pixels = problem.empty() ? bodyPixels(img) : 0;
        if (pixels >= 1500) return true;
        std::this_thread::sleep_for(std::chrono::seconds(1));
        return !launch.running();
      },
      120);
  RecordProperty("body_pixels", pixels);
  ASSERT_TRUE(launch.running()) << "the session ended:\n" << launch.describe();
  ASSERT_EQ(problem, "");
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 1024);
  EXPECT_TRUE(drawn) << pixels << " pixels of the hopper's colour after 120 s (want >= 1500)\n" << launch.describe();
  EXPECT_EQ(launch.stop(), 0) << launch.describe();
  xvfb.stop();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);  // rostest's __name:= and the like are left alone
  return RUN_ALL_TESTS();
}
