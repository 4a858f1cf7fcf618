// PNG figures through gnuplot (Debian package gnuplot-nox): the data goes
// into a CSV beside the PNG, so every figure can be redrawn by other tools.
#pragma once

#include <string>
#include <vector>

#include "core/status.h"

namespace ka::exp {

struct Line {
  std::string title;
  int column = 2;           // 1-based column of the data file for y (x is column 1)
  std::string style = "lines";
  std::string color;        // gnuplot colour name or "#rrggbb"; empty: default
  double width = 1.5;
};

struct Panel {
  std::string title, xlabel, ylabel;
  double xmin = 0, xmax = 0;  // both 0: automatic
  std::vector<Line> lines;
  std::vector<std::pair<std::string, double>> hlines;  // horizontal reference lines: title, y
  bool errorband = false;   // lines[0] is the mean, columns +1/+2 the band's low/high
};

struct Figure {
  std::string png_path;
  std::string data_path;   // CSV written by the caller, header row first
  int width_px = 1000;
  int height_px = 700;
  std::vector<Panel> panels;  // stacked vertically
};

// True when gnuplot can be run.
bool GnuplotAvailable();
// Draws the figure; an error when gnuplot is missing or fails.
Status DrawFigure(const Figure& f);

}  // namespace ka::exp
