"""Layout studies (`cellplan sweep`): variants of a cell, each scored by reach (and the simulated cycle),
run locally on a process pool or on a Dask cluster, cached per variant, with the best and the Pareto front.
"""
