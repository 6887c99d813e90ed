"""extract-chat: correct a robot arm's motion in plain language.

An implementation of ExTraCT (Yow et al., "Explainable Trajectory Corrections from
language inputs using Textual description of features"): a correction is matched to a
*feature* by sentence-embedding similarity with the feature's textual description, and
the feature's deformation function changes the trajectory.
"""

__version__ = "0.1.0"
