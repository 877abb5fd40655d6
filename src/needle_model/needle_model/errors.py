"""Domain exceptions of the needle model, with messages a user can act on."""


class NeedleModelError(Exception):
    """Base class of every error raised by needle_model."""


class InvalidParameter(NeedleModelError, ValueError):
    """A parameter is missing, of the wrong type or out of its range.

    The message names the field and the allowed range.
    """

    def __init__(self, field: str, value, allowed: str):
        self.field = field
        self.value = value
        self.allowed = allowed
        super().__init__(f'{field} = {value!r} is invalid: allowed {allowed}')


class InvalidInput(NeedleModelError, ValueError):
    """An input array (pose, shape, point) is empty, non-finite or malformed."""


class ConvergenceError(NeedleModelError, RuntimeError):
    """The spring-plane / arc-length iteration did not converge within its cap."""

    def __init__(self, iterations: int, residual: float, tolerance: float):
        self.iterations = iterations
        self.residual = residual
        self.tolerance = tolerance
        super().__init__(
            f'spring planes did not converge: change {residual:.3e} after '
            f'{iterations} iterations (tolerance {tolerance:.1e})'
        )
