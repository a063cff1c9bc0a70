"""Launch-angle optimiser (manual §3.6–3.7): the rail setting that lands on a target."""

from rocketsim.deliver.solver import DeliveryResult, Iteration, deliver

__all__ = ["DeliveryResult", "Iteration", "deliver"]
