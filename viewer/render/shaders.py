"""Finding the GLSL sources (``shaders/``) and compiling them with moderngl.

Finding and loading are kept apart: :func:`shader_dir` only locates the
folder, in an installed wheel (``viewer/shaders``) or in a source checkout
(``shaders/`` beside ``viewer/``); :func:`load_program` reads and compiles.
"""

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent.parent


class ShaderError(RuntimeError):
    """A shader file is missing or does not compile; the message names the file."""


def shader_dir():
    for candidate in (_PACKAGE / "shaders", _PACKAGE.parent / "shaders"):
        if (candidate / "phong_mesh.vert").is_file():
            return candidate
    raise ShaderError(
        f"the GLSL shaders were not found in {_PACKAGE / 'shaders'} or "
        f"{_PACKAGE.parent / 'shaders'}; reinstall the package"
    )


def read_shader(filename):
    path = shader_dir() / filename
    try:
        return path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ShaderError(f"cannot read shader {path}: {exc.strerror or exc}") from None


def load_program(ctx, name):
    """Compile ``shaders/<name>.vert`` + ``.frag`` (and ``.geom`` if there is one) into a Program."""
    geometry = f"{name}.geom" if (shader_dir() / f"{name}.geom").is_file() else None
    try:
        return ctx.program(
            vertex_shader=read_shader(f"{name}.vert"),
            geometry_shader=read_shader(geometry) if geometry else None,
            fragment_shader=read_shader(f"{name}.frag"),
        )
    except Exception as exc:  # moderngl raises its own Error with the GLSL log
        if isinstance(exc, ShaderError):
            raise
        raise ShaderError(f"shader program '{name}' failed to compile: {exc}") from None
