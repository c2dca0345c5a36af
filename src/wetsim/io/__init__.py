"""Input and output: the files results live in.

One netCDF file per case, written with netCDF4 alone (``case_file``, its contract), and
one dataset per study (``netcdf``, xarray), CF-clean, readable without the solver (their
CF flags read as words by ``flags``), and where a result comes from: versions, commit,
case and code hashes (``provenance``).

May import: :mod:`wetsim.studies`, :mod:`wetsim.cases` and the layers below, xarray and
netCDF4.
"""
