// write_map_image (--map-dump): the picture is a binary PPM of the drawn part of the map plus its
// margin, north up, with the route, the robot and the goal in their colours; a path that cannot
// be written is an error, not a crash.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "services/fuzzy_controller/map_image.h"

namespace pmesh::fuzzy {
namespace {

struct Picture {
  int width = 0, height = 0;
  std::string pixels;
  std::array<unsigned char, 3> at(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return {static_cast<unsigned char>(pixels[i]), static_cast<unsigned char>(pixels[i + 1]),
            static_cast<unsigned char>(pixels[i + 2])};
  }
};

Picture read_ppm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic, comment;
  Picture p;
  int maxval = 0;
  in >> magic;
  in.ignore(1);
  std::getline(in, comment);  // the writer's one comment line
  in >> p.width >> p.height >> maxval;
  in.ignore(1);
  p.pixels.resize(static_cast<size_t>(p.width) * p.height * 3);
  in.read(p.pixels.data(), static_cast<std::streamsize>(p.pixels.size()));
  EXPECT_TRUE(in.good());
  EXPECT_EQ(in.peek(), std::char_traits<char>::eof());  // nothing after the pixels
  EXPECT_EQ(magic, "P6");
  EXPECT_EQ(comment.rfind("# ", 0), 0u);
  EXPECT_EQ(maxval, 255);
  return p;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("map_image_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(MapImage, DrawsTheMapCroppedWithRouteRobotAndGoal) {
  SonarMap map;
  int ix, iy;
  ASSERT_TRUE(map.cell_of(2.0, 0.0, ix, iy));
  map.set_log_odds(ix, iy, 3);  // one obstacle cell 2 m ahead
  Route route;
  route.found = true;
  route.points = {{0.5, 0}, {1.0, 0.5}};
  MapImageContent content{&map, &route, OdometrySnapshot{0, 0, 0, 0}, RoutePoint{1.0, -1.0}, 1.0};
  const std::string path = temp_path("ok.ppm");
  ASSERT_EQ(write_map_image(content, path), "");
  const Picture p = read_ppm(path);
  // Cells from x = -1.0 to 3.1 m and y = -2.0 to 1.6 m (the robot, the obstacle, the goal and the
  // route's top point, each grown by the 1 m margin): 41 x 36.
  EXPECT_EQ(p.width, 41);
  EXPECT_EQ(p.height, 36);
  // Row 0 is the top (y from 1.5 to 1.6 m): the map's y grows upwards in the picture.
  auto pixel = [&](double x, double y) {
    return p.at(static_cast<int>((x + 1.0) / 0.1), static_cast<int>((1.6 - y) / 0.1));
  };
  using Rgb = std::array<unsigned char, 3>;
  EXPECT_EQ(pixel(2.05, 0.05), (Rgb{0, 0, 0}));         // the obstacle
  EXPECT_EQ(pixel(1.05, 0.55), (Rgb{220, 30, 30}));     // a route point
  EXPECT_EQ(pixel(1.05, -0.95), (Rgb{20, 170, 40}));    // the goal
  EXPECT_EQ(pixel(0.05, 0.05), (Rgb{30, 80, 230}));     // the robot
  EXPECT_EQ(pixel(-0.85, 1.35), (Rgb{160, 160, 160}));  // unknown
  std::filesystem::remove(path);
}

TEST(MapImage, AnUnwritablePathIsAnErrorNamingIt) {
  SonarMap map;
  MapImageContent content{&map, nullptr, OdometrySnapshot{}, std::nullopt, 1.0};
  const std::string error = write_map_image(content, "/nonexistent-dir/map.ppm");
  EXPECT_NE(error.find("/nonexistent-dir/map.ppm"), std::string::npos) << error;
  EXPECT_EQ(write_map_image({}, temp_path("none.ppm")), "no map to draw");
}

}  // namespace
}  // namespace pmesh::fuzzy
