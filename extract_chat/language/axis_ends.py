"""The state words at the two ends of each axis a complaint can name ("too low" / "too high").

Why a module: `denied_state` ("not too low, it's too high") and `state_then_remedy` ("dead slow,
quicker") both need to know which two words are the ends of one axis, and each had its own copy of
the table; a word added to one would have been missing from the other.
"""

from __future__ import annotations

ENDS: dict[str, tuple[str, int]] = {
    "low": ("height", -1), "high": ("height", 1),
    "slow": ("speed", -1), "fast": ("speed", 1), "quick": ("speed", 1),
    "close": ("distance", -1), "near": ("distance", -1), "far": ("distance", 1),
    "left": ("side", -1), "right": ("side", 1),
    "forward": ("depth", 1), "back": ("depth", -1),
}
"""State word -> (axis, sign): the sign is the way the state lies (+1 high, fast, far, right, forward)."""
