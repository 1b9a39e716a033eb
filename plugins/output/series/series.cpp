// Registers the series writer (SeriesWriter in series_writer.cpp).
#include "series_writer.hpp"

OVOID_PLUGIN(ovoid::output::SeriesWriter, "output", "series", "1.0.0",
             "CSV time series: one flushed row per frame with step, time and every monitor")
