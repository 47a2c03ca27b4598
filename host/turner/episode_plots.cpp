#include "episode_plots.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "turner/vision/image.hpp"

namespace turner::cli {
namespace {

void run_gnuplot(const std::string& script) {
  std::FILE* pipe = popen("gnuplot 2>&1", "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot: install gnuplot-nox (./run does)");
  std::fputs(script.c_str(), pipe);
  const int status = pclose(pipe);
  if (status != 0) throw std::runtime_error("gnuplot failed: see its message above (is gnuplot-nox installed?)");
}

// The episode's id as a file name: a trial's id names its stage ("eval-original/upper-T8-30g-2").
std::string file_stem(const std::string& id) {
  std::string stem = id;
  for (char& c : stem) {
    if (c == '/' || c == '\\' || c == '\'') c = '-';
  }
  return stem;
}

}  // namespace

std::vector<std::filesystem::path> write_episode_plots(const dataset::Episode& e, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const std::string stem = file_stem(e.id);
  const std::filesystem::path data = folder / (stem + "_traces.dat");
  {
    std::ofstream out(data);
    if (!out) throw std::runtime_error("cannot write " + data.string());
    for (std::size_t k = 0; k < e.leader.size(); ++k) {
      out << static_cast<double>(k) / e.rate_hz;
      for (const std::size_t i : {0u, 1u, 3u, 4u, 5u, 6u})
        out << ' ' << e.leader[k].theta[i] << ' ' << e.follower[k].theta[i];
      out << ' ' << e.follower[k].tau[1] << '\n';
    }
  }
  const std::filesystem::path joints = folder / (stem + "_joints.png");
  const std::filesystem::path torque = folder / (stem + "_tau2.png");
  std::string script = fmt::format(
      "set terminal png size 1200,900\nset output '{}'\nset multiplot layout 3,2 title '{}: leader (solid) and "
      "follower "
      "(dashed) joint angles'\nset grid\nset xlabel 't [s]'\nset ylabel 'rad'\n",
      joints.string(), e.id);
  const char* names[] = {"theta1", "theta2", "theta4", "theta5", "theta6", "theta7"};
  for (int j = 0; j < 6; ++j) {
    script +=
        fmt::format("set title '{}'\nplot '{}' u 1:{} w l lw 2 t 'leader', '' u 1:{} w l dt 2 lw 2 t 'follower'\n",
                    names[j], data.string(), 2 + 2 * j, 3 + 2 * j);
  }
  script += "unset multiplot\n";
  script += fmt::format(
      "set terminal png size 1000,500\nset output '{}'\nset title '{}: follower theta2 reaction torque'\nset grid\n"
      "set xlabel 't [s]'\nset ylabel 'N m'\n",
      torque.string(), e.id);
  if (e.measured_completion_time_s >= 0.0) {
    script += fmt::format(
        "set arrow from {0},graph 0 to {0},graph 1 nohead lc rgb 'red'\nset label 't_f = {0:.3f} s' at {0},graph 0.92 "
        "offset 1,0\n",
        e.measured_completion_time_s);
  }
  script +=
      fmt::format("plot '{}' u 1:14 w l lw 2 t 'tau_res,2', 1.2 w l dt 2 t '+1.2 N m', -1.2 w l dt 2 t '-1.2 N m'\n",
                  data.string());
  run_gnuplot(script);
  std::filesystem::remove(data);
  std::vector<std::filesystem::path> written = {joints, torque};
  if (!e.start_image.empty()) {
    written.push_back(folder / (stem + "_start.png"));
    vision::write_png(e.start_image, written.back());
  }
  if (!e.end_image.empty()) {
    written.push_back(folder / (stem + "_end.png"));
    vision::write_png(e.end_image, written.back());
  }
  return written;
}

}  // namespace turner::cli
