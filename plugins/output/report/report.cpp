// Registers the report writer (ReportWriter in report_writer.cpp).
#include "report_writer.hpp"

OVOID_PLUGIN(ovoid::output::ReportWriter, "output", "report", "1.0.0",
             "one self-contained HTML page per run: status, monitors, time-series plots, side view "
             "coloured by speed, orientation roses")
