"""Running a model: one run (inference), exports, reports, output folders, head parallelism."""
