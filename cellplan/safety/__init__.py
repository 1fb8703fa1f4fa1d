"""Safety: ISO 13855 minimum distances of protective devices, and the cell checks that use them.

Later: ISO/TS 15066 speed and separation monitoring in the simulated cycle.
"""
