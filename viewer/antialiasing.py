"""When the window's scene is anti-aliased: every frame, or once the picture is still.

Multisampling (MSAA) costs almost nothing on a graphics card, but a software
renderer (Mesa's llvmpipe on a laptop without a usable driver, every CI
machine) stores and averages every sample on the CPU: 4x MSAA there costs
several times the whole scene.  So the window has a policy, the state's
``display.antialiasing``:

* ``"every frame"``: MSAA on every frame (what a GPU does at no cost);
* ``"when still"``: frames that move are drawn without MSAA, and once the
  picture has settled one MSAA frame is drawn and then shown again until
  something changes: a still picture, the one a class looks at and a
  screenshot saves, is always anti-aliased;
* ``"auto"`` (the default): "when still" on a software renderer, "every
  frame" on a GPU.

``display.msaa_samples`` gives the number of samples (0: no anti-aliasing
at all).  Headless snapshots draw one still picture, always with their samples.
"""

ANTIALIASING_CHOICES = ("auto", "every frame", "when still")

# Substrings of GL_RENDERER that name a renderer without a GPU behind it (compared in lower case).
SOFTWARE_RENDERERS = (
    "llvmpipe",  # Mesa, Linux/macOS/Windows: what CI and a driverless laptop get
    "softpipe",
    "swrast",
    "software rasterizer",  # older Mesa software paths
    "swiftshader",  # Google's CPU renderer (Chrome, some VMs)
    "microsoft basic render",  # Windows without a vendor driver
    "gdi generic",  # Windows' OpenGL 1.1 fallback
    "apple software renderer",
)


def is_software_renderer(gl_renderer):
    """True when ``gl_renderer`` (the GL_RENDERER string) is a CPU renderer."""
    name = str(gl_renderer).lower()
    return any(software in name for software in SOFTWARE_RENDERERS)


def effective_policy(setting, software):
    """``"every frame"`` or ``"when still"``: what ``setting`` means on this renderer."""
    if setting not in ANTIALIASING_CHOICES:
        raise ValueError(f"antialiasing must be one of {', '.join(ANTIALIASING_CHOICES)}, got {setting!r}")
    if setting == "auto":
        return "when still" if software else "every frame"
    return setting
