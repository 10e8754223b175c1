#!/usr/bin/python3
"""Figures of a calibration run: the same as a UCS run (the last test, with the calibrated
material). usage: calibrate.py OUTDIR"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ucs  # noqa: E402

if __name__ == "__main__":
    ucs.main(sys.argv[1])
