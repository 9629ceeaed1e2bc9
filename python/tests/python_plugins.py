"""Python plugins the tests compose into games (python:python_plugins.<Class>)."""

import numpy as np

import gig


class ExactAttacker:
    """the worst cut by gig.mas.worst_attack, as jamming-exact finds it"""

    exact = True
    version = "1.0.0"

    def __init__(self, params, model):
        self.budget = params["budget"]
        self.model = model

    def best_response(self, state):
        found = gig.mas.worst_attack(state["positions"], state["links"], state["budget"],
                                     targets=state["candidates"], weight=state["weights"])
        return {"cut": found["cut"], "details": {"value_seen": found["value"]}}


class PairAttacker:
    """cuts the first candidate, named by its robot ids"""

    parameters = {"shift": 0}

    def __init__(self, params, model):
        self.robots = model["robots"]
        self.shift = params["shift"]

    def best_response(self, state):
        k = state["candidates"][self.shift]
        i, j = state["links"][k]
        return [(self.robots[i], self.robots[j])]


class ProtectedCutter:
    """returns a protected link: gig must refuse it"""

    def __init__(self, params, model):
        self.protected = [k for k, p in enumerate(model["protected"]) if p]

    def best_response(self, state):
        return self.protected[:1]


class FailingInit:
    def __init__(self, params, model):
        raise ValueError("threshold must be positive")

    def best_response(self, state):
        return []


class TowardsCentre:
    """moves each robot a fixed step towards the centroid of all robots"""

    parameters = {"step": 0.1}

    def __init__(self, params, model):
        self.step = params["step"]

    def update(self, state):
        x = state["positions"][:, :2]
        mine = x[state["controls"]]
        towards = x.mean(axis=0) - mine
        norm = np.maximum(np.linalg.norm(towards, axis=1, keepdims=True), 1e-12)
        return {"move": self.step * towards / norm, "details": {"cuts": len(state["anticipated"])}}


class Drifts:
    """moves its robots a fixed step along y: every distance between them stays"""

    parameters = {"step": 0.1}

    def __init__(self, params, model):
        self.step = params["step"]

    def update(self, state):
        move = np.zeros((len(state["controls"]), 2))
        move[:, 1] = self.step
        return {"move": move, "details": {"cuts": len(state["anticipated"])}}


class NotAClassHolder:
    pass


not_a_class = 3


class Chatty(ExactAttacker):
    """ExactAttacker that prints what it cuts (output must reach the terminal)"""

    def best_response(self, state):
        answer = super().best_response(state)
        print("chatty cut", answer["cut"])
        return answer


class MaskAttacker(ExactAttacker):
    """ExactAttacker's cut, returned as a mask of the model's links; it hands
    gig's own mask state["protected"] to worst_attack as it is"""

    def best_response(self, state):
        found = gig.mas.worst_attack(state["positions"], state["links"], state["budget"],
                                     targets=state["candidates"], weight=state["weights"],
                                     protected=state["protected"])
        mask = np.zeros(len(state["links"]), dtype=bool)
        mask[found["cut"]] = True
        return mask


class ReturnsBadCut:
    """returns parameters["cut"] (or, when it is "nan", "huge" or "mask3",
    NaN, 2**70 or a mask of three links) as its cut"""

    parameters = {"cut": None}

    def __init__(self, params, model):
        special = {"nan": [float("nan")], "huge": [2 ** 70], "mask3": [True, False, True]}
        self.cut = special.get(params["cut"], params["cut"]) if isinstance(params["cut"], str) else params["cut"]

    def best_response(self, state):
        return self.cut


class BadDetails:
    """cuts nothing, with details that are not JSON data (a NaN)"""

    def __init__(self, params, model):
        pass

    def best_response(self, state):
        return {"cut": [], "details": {"seen": 1, "gap": float("nan")}}


class Both:
    """has both a follower's and a player's method"""

    def best_response(self, state):
        return []

    def update(self, state):
        return np.zeros((len(state["controls"]), 2))


class Interrupts:
    """a player that is sent SIGINT while it works (Ctrl-C), then works on for
    at most two seconds"""

    def __init__(self, params, model):
        pass

    def update(self, state):
        import signal
        import time
        signal.raise_signal(signal.SIGINT)
        for _ in range(40):
            time.sleep(0.05)
        return np.zeros((len(state["controls"]), 2))


class Sleeps:
    """a player whose update says so on stdout and then never returns (it
    gives up after parameters["seconds"])"""

    parameters = {"seconds": 30.0}

    def __init__(self, params, model):
        self.seconds = params["seconds"]

    def update(self, state):
        import time
        print("sleeping", flush=True)
        end = time.monotonic() + self.seconds
        while time.monotonic() < end:
            time.sleep(0.05)
        return np.zeros((len(state["controls"]), 2))


def _lambda2_without(state, robot):
    """λ₂ of the state's network without `robot` (the others, the links
    already removed gone): what the remaining-network rule values."""
    keep = [q for q in state["alive"] if q != robot]
    index = {q: p for p, q in enumerate(keep)}
    links = [k for k, (i, j) in enumerate(state["links"])
             if i in index and j in index and not state["removed"][k]]
    ends = np.array([[index[state["links"][k][0]], index[state["links"][k][1]]]
                     for k in links]).reshape(-1, 2)
    return gig.mas.lambda2(state["positions"][keep], ends, weight=state["weights"][links])


class WorstRobot:
    """removes the robot whose loss leaves the least λ₂ (docs/python.md)"""

    exact = True
    action_items = ["robots"]

    def __init__(self, params, model):
        pass

    def best_response(self, state):
        best = min(state["candidate_robots"], key=lambda r: _lambda2_without(state, r))
        return {"robots": [best], "value": _lambda2_without(state, best)}


class IsolatingRobot(WorstRobot):
    """removes the first robot and values it as an isolated vertex (λ₂ = 0)"""

    def best_response(self, state):
        return {"robots": [state["candidate_robots"][0]], "value": 0.0}


class OwnValueRobot:
    """removes the first candidate robot and reports its own value, 0.125"""

    action_items = ["robots"]
    value_rule = None

    def __init__(self, params, model):
        pass

    def best_response(self, state):
        return {"robots": [state["candidate_robots"][0]], "value": 0.125}


class UndeclaredRobots:
    """a link attacker (no declaration) that returns robots"""

    def __init__(self, params, model):
        pass

    def best_response(self, state):
        return {"robots": ["ugv.1"]}


class BadItems(WorstRobot):
    """declares an item the MAS game does not know"""

    action_items = ["nodes"]


class IsolatesARobot:
    """a link attacker (no declaration) that cuts every link of uav.1"""

    def __init__(self, params, model):
        self.links = [k for k, (i, j) in enumerate(model["links"]) if 0 in (i, j)]

    def best_response(self, state):
        return [k for k in self.links if k in state["candidates"]]


class SeesRobotAttacks:
    """moves its robots a fixed step along y and says which attacks it anticipates"""

    parameters = {"step": 0.05}

    def __init__(self, params, model):
        self.step = params["step"]

    def update(self, state):
        move = np.zeros((len(state["controls"]), 2))
        move[:, 1] = self.step
        robots = sorted({r for removed in state["anticipated_robots"] for r in removed})
        return {"move": move, "details": {"attacks": len(state["anticipated"]), "robots": robots,
                                          "cuts": sum(len(c) for c in state["anticipated"])}}
