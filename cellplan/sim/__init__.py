"""Simulation of the cycle (next issues): motions, the multi-robot timeline, certified collision checking.

Empty today; it will build on kinematics and reach, and hand typed results to render.
"""
