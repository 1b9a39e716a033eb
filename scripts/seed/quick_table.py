#!/usr/bin/env python3
"""Prints time, U, pressure drop / bed weight, bed height, porosity, contacts of a
series.csv every K rows:  quick_table.py RUN_DIR WEIGHT_PER_AREA [K]"""
import csv
import sys

d, w = sys.argv[1], float(sys.argv[2])
k = int(sys.argv[3]) if len(sys.argv) > 3 else 10
rows = list(csv.DictReader(open(d + "/series.csv")))
for x in rows[::k]:
    print(f"{float(x['time [s]']):7.3f} U={float(x['superficial_velocity [m/s]']):6.3f} "
          f"dP/W={float(x['pressure_drop [Pa]'])/w:7.3f} H={float(x['bed_height [m]']):.4f} "
          f"eps={x.get('porosity [-]', '')[:5]:5s} contacts={x['contacts [-]']}")
