"""What both sweeps start from: the critical heights, the boxes that start or end
at each, and the one-arc graphs of boxes that touch nothing."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reeb_scad.graph import RawGraph


@dataclass(frozen=True)
class Events:
    """The distinct bottoms and tops of boxes along the height axis, in order, and
    for the ``k``-th height the boxes that start there and those that end there.

    >>> boxes = np.array([[[0, 0, 0], [1, 1, 2]], [[0, 0, 1], [1, 1, 2]]], float)
    >>> events = Events.of(boxes, axis=2)
    >>> events.heights, events.starts(1), events.ends(2)
    ([0.0, 1.0, 2.0], [1], [0, 1])
    """

    heights: list[float]
    start_order: list[int]
    start_bounds: list[int]
    end_order: list[int]
    end_bounds: list[int]

    @classmethod
    def of(cls, boxes: np.ndarray, axis: int) -> Events:
        low, high = boxes[:, 0, axis], boxes[:, 1, axis]
        heights = np.unique(np.concatenate([low, high]))
        start_order, start_bounds = by_height(np.searchsorted(heights, low), len(heights))
        end_order, end_bounds = by_height(np.searchsorted(heights, high), len(heights))
        return cls(heights.tolist(), start_order, start_bounds, end_order, end_bounds)

    def starts(self, k: int) -> list[int]:
        return self.start_order[self.start_bounds[k] : self.start_bounds[k + 1]]

    def ends(self, k: int) -> list[int]:
        return self.end_order[self.end_bounds[k] : self.end_bounds[k + 1]]

    def changes(self, k: int) -> int:
        """How many boxes start or end at the ``k``-th height."""
        return (
            self.start_bounds[k + 1]
            - self.start_bounds[k]
            + self.end_bounds[k + 1]
            - self.end_bounds[k]
        )


def by_height(height_of_box: np.ndarray, count: int) -> tuple[list[int], list[int]]:
    """Boxes ordered by the index of their height (box order within one height),
    and where each of the ``count`` heights' run begins and ends."""
    order = np.argsort(height_of_box, kind="stable")
    bounds = np.searchsorted(height_of_box[order], np.arange(count + 1))
    return order.tolist(), bounds.tolist()


def add_lone_boxes(raw: RawGraph, boxes: np.ndarray, axis: int) -> None:
    """A minimum, a maximum and the arc between them for each of ``boxes``."""
    count, first = len(boxes), len(raw.heights)
    heights = np.concatenate([boxes[:, 0, axis], boxes[:, 1, axis]])
    points = np.tile((boxes[:, 0, :] + boxes[:, 1, :]) / 2, (2, 1))
    points[:, axis] = heights
    bottom = first + np.arange(count)
    raw.heights = np.concatenate([np.asarray(raw.heights, np.float64), heights])
    raw.points = np.concatenate([np.asarray(raw.points, np.float64).reshape(-1, 3), points])
    arcs = np.asarray(raw.arcs, np.int64).reshape(-1, 2)
    raw.arcs = np.concatenate([arcs, np.stack([bottom, bottom + count], axis=1)])
