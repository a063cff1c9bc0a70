"""Every name the package advertises resolves to the object in its home module."""

from __future__ import annotations

from importlib import import_module

import pytest

import rocketsim


@pytest.mark.parametrize("name", sorted(rocketsim._EXPORTS))
def test_export_resolves(name: str) -> None:
    assert getattr(rocketsim, name) is getattr(import_module(rocketsim._EXPORTS[name]), name)


def test_unknown_name_is_an_attribute_error() -> None:
    with pytest.raises(AttributeError):
        rocketsim.no_such_thing  # noqa: B018
