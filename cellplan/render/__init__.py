"""Renderers: result objects -> text for people, JSON for programs, reports."""
