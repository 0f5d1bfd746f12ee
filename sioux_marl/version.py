"""The env id: bumped with any change to what an agent sees, does or is rewarded for (the env
docstring's "Version history" says what each changed). A leaf module, so that every part that
records or checks it imports it without importing the env."""

__version__ = "0.4.0"  # the package's (pyproject.toml's); results record it
ENV_ID = "sioux_marl_v1"
# What a result that records no env id was computed on: the versions before ids were recorded.
UNVERSIONED_ENV = "sioux_marl_v0"
# The env settings that choose what the agents observe and are rewarded by: part of the task, so an
# identity records each that is not the paper's ("paper"). With the paper's an identity is what it
# was before these were choices, and every result recorded then stays valid.
TASK_CHOICES = ("signal_reward", "route_reward", "signal_observation", "route_observation")
PAPER_CHOICE = "paper"
# Settings whose default is the scenario's own are part of the task too, each recorded only where it
# is not the scenario's, so as not to change identities: the demand model ("source" for a scenario
# with route files of its own, else "od") and how halting is counted (scenario.json's
# halting_counts, "per_second" where it has none).
SCENARIO_CHOICES = ("demand_model", "halting_counts")
