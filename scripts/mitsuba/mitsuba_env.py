"""Imports Mitsuba 3 for the cross-check scripts: through the peer's mi_env.py when the peer folder
is given (it picks a libLLVM >= 16 for the llvm variants), else directly (DRJIT_LIBLLVM_PATH must
then point at a usable libLLVM). Sets the variant and registers lancer's Python plugins."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PEER = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "peers", "mitsuba"))


def load(variant="llvm_ad_rgb", peer=None, plugins=True):
    """Returns the mitsuba module with `variant` set (and the lancer plugins registered)."""
    peer = peer or os.environ.get("LANCER_MITSUBA_PEER") or DEFAULT_PEER
    if HERE not in sys.path:
        sys.path.insert(0, HERE)
    if os.path.isfile(os.path.join(peer, "mi_env.py")):
        if peer not in sys.path:
            sys.path.append(peer)
        from mi_env import mi, set_variant  # noqa: E402 (the peer's loader)
        set_variant(variant)
    else:
        import mitsuba as mi
        mi.set_variant(variant)
    if plugins:
        import lancer_to_mitsuba
        lancer_to_mitsuba.register()
    return mi
