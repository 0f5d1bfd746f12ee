"""The paper's experiments (Table 2, Figs. 8-12) and baseline comparisons, one command each."""
