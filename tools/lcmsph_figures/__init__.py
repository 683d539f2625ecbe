"""Figures from lcmsph run directories; the command line is tools/lcmsph_plot.py.

Modules: run_data (reading a run: load_run), vtp (particle snapshots), geometry (the mold, from
geometry.json), fill_map (the fill-time map and front measurements), drawing, figures (one run),
compare (runs), manifest (manifest.json: what each figure shows).
"""
