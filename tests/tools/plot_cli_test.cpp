// drft plot end to end: the Froude-collapse figure of three gravity runs, its format and the errors.
#include <gtest/gtest.h>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "map_cli_util.hpp"
#include "trajectory_plot.hpp"

namespace drft {
namespace {

using test::run_drft;
using test::slurp;

struct Columns {
  std::vector<double> t_s, t_scaled, x_over_radius, z_over_radius;
};

// The trajectory.csv columns the figure is drawn from, read here independently of drft.
Columns read_columns(const std::string& file) {
  Columns c;
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("t_s,x_m,z_m,", 0), 0u) << line;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) v.push_back(std::stod(f));
    if (v.size() < 10) continue;
    c.t_s.push_back(v[0]);
    c.t_scaled.push_back(v[7]);
    c.x_over_radius.push_back(v[8]);
    c.z_over_radius.push_back(v[9]);
  }
  return c;
}

std::string example_config() { return std::string(DRFT_SOURCE_DIR) + "/data/configs/paper_example.json"; }

TEST(PlotCli, ThreeGravityRunsMakeTheCollapseFigure) {
  const std::string dir = test::scratch_dir("plot");
  const std::vector<std::string> gravities = {"earth", "moon", "bennu"};
  for (const auto& g : gravities) {
    const auto r = run_drft("run " + example_config() + " -o " + dir + "/" + g + " -q --set gravity=" + g, dir);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string runs = dir + "/earth " + dir + "/moon " + dir + "/bennu";
  const auto png = run_drft("plot " + runs + " -o " + dir + "/collapse.png", dir);
  ASSERT_EQ(png.code, 0) << png.err;
  EXPECT_NE(png.out.find("collapse.png (3 runs)"), std::string::npos) << png.out;
  cairo_surface_t* img = cairo_image_surface_create_from_png((dir + "/collapse.png").c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  int w = 0, h = 0;
  cli::trajectory_picture_size(2, 2, w, h);
  EXPECT_EQ(cairo_image_surface_get_width(img), w);
  EXPECT_EQ(cairo_image_surface_get_height(img), h);
  cairo_surface_destroy(img);

  const auto svg = run_drft("plot " + runs + " -o " + dir + "/collapse.svg -q", dir);
  ASSERT_EQ(svg.code, 0) << svg.err;
  const std::string text = slurp(dir + "/collapse.svg");
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_TRUE(png.err.empty()) << png.err;

  // The physics the figure shows: in (t / sqrt(R/g), x/R, z/R) the three runs are one path, while
  // their times in seconds differ by sqrt(g ratio).
  const Columns earth = read_columns(dir + "/earth/trajectory.csv");
  ASSERT_GT(earth.t_scaled.size(), 10u);
  for (const std::string g : {"moon", "bennu"}) {
    const Columns other = read_columns(dir + "/" + g + "/trajectory.csv");
    ASSERT_EQ(other.t_scaled.size(), earth.t_scaled.size()) << g;
    double worst = 0;
    for (std::size_t k = 0; k < earth.t_scaled.size(); ++k) {
      EXPECT_NEAR(other.t_scaled[k], earth.t_scaled[k], 1e-9) << g << " row " << k;
      worst = std::max({worst, std::fabs(other.x_over_radius[k] - earth.x_over_radius[k]),
                        std::fabs(other.z_over_radius[k] - earth.z_over_radius[k])});
    }
    EXPECT_LT(worst, 1e-6) << g;
    EXPECT_GT(other.t_s.back(), 2.0 * earth.t_s.back()) << g;  // weaker gravity: slower in seconds
  }
}

TEST(PlotCli, BadInputsExitWithStatusTwoNamingThePath) {
  const std::string dir = test::scratch_dir("plot_bad");
  const auto run = run_drft("run " + example_config() + " -o " + dir + "/ok -q", dir);
  ASSERT_EQ(run.code, 0) << run.err;
  std::filesystem::create_directories(dir + "/empty");
  std::filesystem::create_directories(dir + "/broken");
  std::ofstream(dir + "/broken/trajectory.csv") << "t_s,t_scaled,x_over_radius,z_over_radius\n0,0,0,0\n1,1,oops,0\n";
  std::filesystem::create_directories(dir + "/short");
  std::ofstream(dir + "/short/trajectory.csv") << "t_s,t_scaled,x_over_radius,z_over_radius\n0,0,0\n";
  std::filesystem::create_directories(dir + "/nocol");
  std::ofstream(dir + "/nocol/trajectory.csv") << "t_s,x_m\n0,0\n";
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {dir + "/missing -o " + dir + "/a.png", "error: " + dir + "/missing: no such directory"},
      {dir + "/ok " + dir + "/empty -o " + dir + "/a.png", "error: " + dir + "/empty/trajectory.csv: cannot read"},
      {dir + "/broken -o " + dir + "/a.png", "error: " + dir + "/broken/trajectory.csv: line 3: \"oops\""},
      {dir + "/short -o " + dir + "/a.png", "error: " + dir + "/short/trajectory.csv: line 2: 3 fields"},
      {dir + "/nocol -o " + dir + "/a.png", "error: " + dir + "/nocol/trajectory.csv: no column t_scaled"},
      {dir + "/ok -o " + dir + "/a.pdf", "unsupported picture format \".pdf\""},
  };
  for (const Case& c : cases) {
    const auto r = run_drft("plot " + c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.pdf"));
  const auto help = run_drft("plot --help", dir);
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("drft plot out/earth out/moon out/bennu -o collapse.png"), std::string::npos) << help.out;
}

TEST(PlotLabels, RunsAtOneGravityAreToldApartByName) {
  std::vector<cli::TrajectorySeries> s(3);
  s[0].label = s[1].label = "earth (g 9.81 m/s^2)";
  s[2].label = "moon (g 1.62 m/s^2)";
  cli::label_series(s, {"drft", "lammps", "m"}, {});
  EXPECT_EQ(s[0].label, "drft: earth (g 9.81 m/s^2)");
  EXPECT_EQ(s[1].label, "lammps: earth (g 9.81 m/s^2)");
  EXPECT_EQ(s[2].label, "moon (g 1.62 m/s^2)");  // alone at its gravity: unchanged
  cli::label_series(s, {"drft", "lammps", "m"}, {"A", "B", "C"});
  EXPECT_EQ(s[1].label, "B");
}

TEST(PlotCli, LabelsMustMatchTheRunDirectories) {
  const std::string dir = test::scratch_dir("plot_labels");
  ASSERT_EQ(run_drft("run " + example_config() + " -o " + dir + "/a -q", dir).code, 0);
  ASSERT_EQ(run_drft("run " + example_config() + " -o " + dir + "/b -q --set launch.angle_deg=30", dir).code, 0);
  const auto ok = run_drft("plot " + dir + "/a " + dir + "/b -o " + dir + "/ab.png --label one --label two", dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
  const auto bad = run_drft("plot " + dir + "/a " + dir + "/b -o " + dir + "/bad.png --label one", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--label: 1 labels for 2 run directories"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.png"));
}

}  // namespace
}  // namespace drft
