"""The imgui side panels (panels.py) and what the window and headless hosts share (host.py)."""
