"""Shared test configuration: headless matplotlib, repo root on the path."""
import os

os.environ.setdefault("MPLBACKEND", "Agg")
