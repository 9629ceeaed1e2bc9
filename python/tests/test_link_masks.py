"""gig.mas.worst_attack takes links as indices (integers) or as a mask (one
bool per link, as gig's state dicts give `protected`); a bool is never read
as an index. The truth: the same call with the mask's indices."""

import numpy as np
import pytest

import gig

# A square with one diagonal: links 0..4.
POSITIONS = [[0, 0], [1, 0], [1, 1], [0, 1]]
LINKS = [[0, 1], [1, 2], [2, 3], [0, 3], [0, 2]]
WEIGHTS = [1.0, 2.0, 0.5, 1.5, 0.7]


def attack(**kw):
    return gig.mas.worst_attack(POSITIONS, LINKS, 2, weight=WEIGHTS, **kw)


@pytest.mark.parametrize("mask", [
    [False, False, False, True, True],
    np.array([False, False, False, True, True]),
    (False, False, False, True, True),
])
def test_a_protected_mask_protects_its_links(mask):
    by_mask, by_index = attack(protected=mask), attack(protected=[3, 4])
    assert by_mask == by_index
    assert by_mask["candidates"] == [0, 1, 2]
    # Read as indices, the mask would protect links 0 and 1 instead.
    assert by_mask != attack(protected=[0, 1])


def test_a_targets_mask_is_its_links():
    assert attack(targets=[True, True, False, False, True]) == attack(targets=[0, 1, 4])


@pytest.mark.parametrize("protected, words", [
    ([False, True], "a mask of 2 bools, but there are 5 links"),
    ([True], "a mask of 1 bools, but there are 5 links"),
    (np.array([True] * 6), "a mask of 6 bools"),
    ([0, True], "protected[1]: True is a bool among link indices"),
    (True, "expected link indices"),
    ([1.0], "protected[0]: expected an integer link index"),
    ([np.nan], "protected[0]: expected an integer link index"),
    ([2 ** 70], "protected[0]: link index 1180591620717411303424 is out of range [0, 5)"),
    ([5], "link index 5 is out of range [0, 5)"),
])
def test_what_is_neither_indices_nor_a_mask_is_refused(protected, words):
    with pytest.raises(ValueError) as e:
        attack(protected=protected)
    assert words in str(e.value)


def test_indices_as_numpy_integers():
    assert attack(protected=np.array([3, 4])) == attack(protected=[3, 4])
    assert attack(protected=[np.int64(3), np.int32(4)]) == attack(protected=[3, 4])
    assert attack(protected=[]) == attack()


@pytest.mark.parametrize("budget, words", [
    (2 ** 70, "budget: 1180591620717411303424 is out of range"),
    (True, "budget: expected an integer ≥ 0, got True"),
    (1.5, "budget: expected an integer ≥ 0, got 1.5"),
    (-1, "budget: expected an integer ≥ 0, got -1"),
])
def test_a_budget_that_is_not_an_integer_in_range_is_refused(budget, words):
    with pytest.raises(ValueError) as e:
        gig.mas.worst_attack(POSITIONS, LINKS, budget, weight=WEIGHTS)
    assert words in str(e.value)
