"""``parse_scheduler``: the one check of a ``--scheduler`` value (no Dask needed)."""

from __future__ import annotations

import pytest

from rocketsim.errors import InputError
from rocketsim.monte.cluster import DEFAULT_LOCAL_WORKERS, parse_scheduler


@pytest.mark.parametrize("text,expected", [
    ("local", ("local", DEFAULT_LOCAL_WORKERS)),
    ("local:3", ("local", 3)),
    (" tcp://10.0.0.5:8786 ", ("address", "tcp://10.0.0.5:8786")),
    ("scheduler.example.org:8786", ("address", "scheduler.example.org:8786")),
    ("tls://[::1]:8786", ("address", "tls://[::1]:8786")),
])
def test_good_values(text: str, expected: tuple) -> None:
    assert parse_scheduler(text) == expected


@pytest.mark.parametrize("text,words", [
    ("local:0", "worker count"),
    ("local:two", "worker count"),
    ("   ", "is empty"),
    ("tcp://host", "expected tcp://HOST:PORT"),        # Dask needs the port
    ("tcp://host:70000", "expected tcp://HOST:PORT"),  # no such port
    ("http://host:8786", "expected tcp://HOST:PORT"),  # not a Dask protocol
    ("tcp://bad host:8786", "expected tcp://HOST:PORT"),
])
def test_bad_values_name_the_option(text: str, words: str) -> None:
    with pytest.raises(InputError) as caught:
        parse_scheduler(text)
    line = str(caught.value.problems[0])
    assert "--scheduler" in line and words in line
