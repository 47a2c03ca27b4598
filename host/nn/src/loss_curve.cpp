#include "turner/nn_host/loss_curve.hpp"

#include <fmt/core.h>
#include <fmt/os.h>

#include <cstdio>
#include <cstdlib>

namespace turner::nn_host {

void write_loss_csv(const std::filesystem::path& path, const std::vector<EpochRecord>& history) {
  auto out = fmt::output_file(path.string());
  out.print("epoch,training_loss,validation_loss,seconds\n");
  for (const EpochRecord& e : history) {
    out.print("{},{:.9g},{:.9g},{:.3f}\n", e.epoch, e.training_loss, e.validation_loss, e.seconds);
  }
}

std::optional<std::string> plot_loss_png(const std::filesystem::path& csv, const std::filesystem::path& png,
                                         std::size_t best_epoch, const std::string& title) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    return "gnuplot is not installed (apt-get install gnuplot-nox); the curves are in " + csv.string();
  }
  FILE* const gnuplot = popen("gnuplot", "w");
  if (gnuplot == nullptr) return "gnuplot could not be started";
  const std::string script = fmt::format(
      "set terminal png size 900,560\n"
      "set output '{}'\n"
      "set datafile separator ','\n"
      "set title '{}'\n"
      "set xlabel 'epoch'\n"
      "set ylabel 'MSE (normalised units)'\n"
      "set logscale y\n"
      "set grid\n"
      "set key top right\n"
      "set arrow from {},graph 0 to {},graph 1 nohead dashtype 2 linecolor rgb 'gray'\n"
      "plot '{}' using 1:2 skip 1 with lines linewidth 2 title 'training', "
      "'' using 1:3 skip 1 with lines linewidth 2 title 'validation (best at epoch {})'\n",
      png.string(), title, best_epoch, best_epoch, csv.string(), best_epoch);
  std::fputs(script.c_str(), gnuplot);
  if (pclose(gnuplot) != 0) return "gnuplot failed to draw " + png.string();
  return std::nullopt;
}

}  // namespace turner::nn_host
