"""Reach: the poses a cell asks of its robots, reach verdicts with reasons, workspace models.

Owns the workspace centre c_w, the reach thresholds and the reach estimates (one home each).
"""
