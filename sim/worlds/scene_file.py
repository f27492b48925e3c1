"""Loading a scene file (YAML) into its pydantic model: shared by the rendered scenes."""
from __future__ import annotations

from pathlib import Path

import yaml
from pydantic import BaseModel, ValidationError

SCENES_DIR = Path(__file__).resolve().parents[1] / "scenes"


def load_scene_file(model: type[BaseModel], scene, default: Path, kind: str) -> tuple[BaseModel, str]:
    """Scene spec from a path (absolute, relative to the working directory, or a name in
    `uibvs_sim/scenes/`), a mapping, a `model` instance, or None (`default`). Returns (spec,
    source); an invalid file raises ValueError with one `source: key.path: reason` line per error."""
    if isinstance(scene, model):
        return scene, "<spec>"
    if isinstance(scene, dict):
        data, source = scene, "<dict>"
    else:
        path = default if scene is None else Path(scene)
        if not path.is_file():
            for cand in (SCENES_DIR / path, SCENES_DIR / f"{path}.yaml"):
                if cand.is_file():
                    path = cand
                    break
            else:
                known = ", ".join(sorted(p.stem for p in SCENES_DIR.glob("*.yaml")))
                raise ValueError(f"scene: no file {str(scene)!r} (shipped scenes: {known})")
        with open(path) as fh:
            data = yaml.safe_load(fh)
        source = str(path)
    try:
        return model.model_validate(data), source
    except ValidationError as exc:
        lines = []
        for e in exc.errors():
            loc = ".".join(str(x) for x in e["loc"])
            lines.append(f"{source}: {loc + ': ' if loc else ''}{e['msg']}")
        raise ValueError(f"invalid {kind} scene:\n" + "\n".join(lines)) from None
