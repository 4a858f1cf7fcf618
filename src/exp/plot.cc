#include "exp/plot.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "core/io.h"

namespace ka::exp {

bool GnuplotAvailable() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

static std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("''") : std::string(1, c);
  return q + "'";
}

Status DrawFigure(const Figure& f) {
  std::ostringstream g;
  g << "set terminal pngcairo size " << f.width_px << "," << f.height_px << " font 'Sans,10'\n";
  g << "set output " << Quote(f.png_path + ".tmp") << "\n";
  g << "set datafile separator ','\nset key outside right top\nset grid\n";
  g << "set multiplot layout " << f.panels.size() << ",1\n";
  for (const Panel& p : f.panels) {
    g << "set title " << Quote(p.title) << "\nset xlabel " << Quote(p.xlabel) << "\nset ylabel " << Quote(p.ylabel)
      << "\n";
    if (p.xmin != 0 || p.xmax != 0) g << "set xrange [" << p.xmin << ":" << p.xmax << "]\n";
    else g << "set autoscale x\n";
    g << "plot ";
    bool first = true;
    for (std::size_t i = 0; i < p.lines.size(); ++i) {
      const Line& l = p.lines[i];
      if (!first) g << ", ";
      first = false;
      if (p.errorband && i == 0) {
        g << Quote(f.data_path) << " using 1:" << l.column + 1 << ":" << l.column + 2
          << " every ::1 with filledcurves fs transparent solid 0.25 noborder"
          << (l.color.empty() ? "" : " lc rgb " + Quote(l.color)) << " title " << Quote(l.title + " (band)") << ", ";
      }
      g << Quote(f.data_path) << " using 1:" << l.column << " every ::1 with " << l.style << " lw " << l.width
        << (l.color.empty() ? "" : " lc rgb " + Quote(l.color)) << " title " << Quote(l.title);
    }
    for (const auto& [title, y] : p.hlines) {
      if (!first) g << ", ";
      first = false;
      g << y << " with lines dt 2 lw 1.5 title " << Quote(title);
    }
    g << "\n";
  }
  g << "unset multiplot\nset output\n";
  const std::string script = f.png_path + ".gp";
  KA_RETURN_IF_ERROR(WriteFileAtomic(script, g.str()));
  const std::string cmd = "gnuplot " + Quote(script) + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  std::filesystem::remove(script, ec);
  if (rc != 0) {
    std::filesystem::remove(f.png_path + ".tmp", ec);
    return Status::Error("gnuplot failed drawing " + f.png_path + " (is gnuplot-nox installed?)");
  }
  std::filesystem::rename(f.png_path + ".tmp", f.png_path, ec);
  if (ec) return Status::Error("cannot write " + f.png_path);
  return Status::Ok();
}

}  // namespace ka::exp
