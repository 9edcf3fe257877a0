#pragma once
#include "app/command_line.h"

namespace pdamp {

/// `pdamp plot FILE.csv [FILE.csv...] --x COL --y COL [--y COL...] -o OUT.png [options]`: a line plot
/// of columns of CSV files (history.csv, energy.csv, a batch summary.csv, frf.csv, ...), one series per
/// file and y column. Options: --label TEXT (one per series, in order), --title, --x-label, --y-label,
/// --log-x, --log-y, --points (markers on the lines), --size WxH, --legend CORNER (top-right,
/// top-left, bottom-right, bottom-left).
int plot_command(const CommandLine& cl);

}  // namespace pdamp
