"""The imgui panels (viewer.ui.panels); only this package imports imgui."""
