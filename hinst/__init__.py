"""hinst: an open, simulated reproduction of the Hinst interactive-instinct architecture.

Liao, Mao, Qin, Yuan, Zhu, "Hinst: Human-Like Interactive Instinct Enables Robots to Robustly
Accomplish Universal Tasks". See README.md for the map of modules onto the paper.
"""

__version__ = "0.1.0"
