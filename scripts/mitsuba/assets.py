"""lancer's asset search (src/io/asset_path.cpp): a relative path in a scene file is looked for
next to the scene file, then in the folders of LANCER_ASSET_PATH (colon-separated), then in
scenes/ next to the lancer binary (where the build writes generated meshes such as the knot)."""
import os


def resolve(base_dir, rel, lancer=None):
    """The file `rel` names (absolute, normalised), or None; `lancer` is the binary's path."""
    if os.path.isabs(rel):
        places = [rel]
    else:
        places = [os.path.join(base_dir, rel)]
        places += [os.path.join(d, rel) for d in os.environ.get("LANCER_ASSET_PATH", "").split(":") if d]
        if lancer:
            places.append(os.path.join(os.path.dirname(os.path.abspath(lancer)), "scenes", rel))
    for p in places:
        if os.path.isfile(p):
            return os.path.normpath(os.path.abspath(p))
    return None
