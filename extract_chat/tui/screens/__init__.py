"""Screens: the main conversation and the help overlay."""
