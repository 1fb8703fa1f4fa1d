"""Simulation of the cycle: motions (sim.motion, sim.moves), programs from tasks (sim.program), the multi-robot
timeline (sim.timeline) and the cycle (sim.simulate); the certified collision and safety checks run on it
(cellplan.safety). Builds on kinematics and reach, hands typed results to render.
"""
