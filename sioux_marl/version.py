"""The env id: bumped with any change to what an agent sees, does or is rewarded for (the env
docstring's "Version history" says what each changed). A leaf module, so that every part that
records or checks it imports it without importing the env."""

__version__ = "0.4.0"  # the package's (pyproject.toml's); results record it
ENV_ID = "sioux_marl_v1"
# What a result that records no env id was computed on: the versions before ids were recorded.
UNVERSIONED_ENV = "sioux_marl_v0"
