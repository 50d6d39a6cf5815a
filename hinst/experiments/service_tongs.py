"""The room's steps with the tongs (:class:`TongsSteps`, a part of
:class:`hinst.experiments.service.ServiceEpisode`): take them off their holder, the taught tongs
skill on the cake, release it onto the human's plate keeping the tongs, put them down. Each runs
the tongs episode's own step (:class:`hinst.experiments.tongs.TongsEpisode`) in the room's
world with its hand, on the room's clock and with its base camera."""

from __future__ import annotations

import numpy as np

from hinst.experiments.episode import ObjectWatch
from hinst.experiments.service_records import StepReport, not_in_room
from hinst.experiments.tongs_sensing import hinge_seen
from hinst.grasp import half_extent_along_x
from hinst.instinct import Phase
from hinst.tooluse import ToolPhase


class TongsSteps:
    """The tongs' steps of the room; they use the room's world, hand, located views and
    bookkeeping (``tool``, ``holding``, ``in_tongs``), so they live on its episode."""

    def _tongs_episode(self, hinge_aim_m: np.ndarray):
        """The tongs' steps in this room: its world, hand, sensor, tongs and cake, with the
        taught skill's policy."""
        from hinst.experiments.teaching import skill_policy, taught_tongs_skill
        from hinst.experiments.tongs import TongsEpisode

        skill = self.tool_skill or taught_tongs_skill()
        return TongsEpisode.in_world(
            skill_policy(skill),
            self.specs["cake"],
            self.world,
            self.hand,
            self.sensor,
            self.tongs,
            self.rack,
            self.bodies["cake"],
            self.human_plate,
            hinge_aim_m,
            seed=self.seed,
        )

    def _pick_tongs(self, name: str) -> StepReport:
        """Take the tongs off their holder: the grasp planned for the hinge the camera saw (the
        top of the tongs' points, less the hinge block the robot knows its tool has)."""
        call = f"pick({name})"
        if self.holding is not None:
            return StepReport(call, False, f"the hand holds {self.holding}")
        if name in self.located:
            self.visual_locate(name)  # look again from here, near the tongs, before reaching
        loc = self.located.get(name)
        if loc is None:
            return StepReport(call, False, f"{name} not located")
        hinge = hinge_seen(self.frames[name], self.tongs.body, loc.top_z_m, self.tongs.config)
        tool = self._tongs_episode(hinge)
        self._grasp = None
        self.target = self.tongs.body
        self._tool_run(tool, tool.go_to_tongs)
        failure = self._tool_run(tool, tool.take_tongs)
        if failure is not None:
            return self._tool_failed(call, failure)
        self.tool, self.holding = tool, name
        return StepReport(call, True, "tongs taken off their holder and held")

    def _tool_run(self, tool, step, *args):
        """One of the tongs episode's steps, on the room's clock and with the base camera's
        pose now; the tongs' trace is kept."""
        tool.t = self.t
        tool.camera_pose_m = self._camera_pose()
        out = step(*args)
        self.t = tool.t
        self.tongs_trace = tool.trace()
        return out

    def _tool_failed(self, call: str, failure: str) -> StepReport:
        """A tongs step failed (judged by the tongs episode); with the tongs gone, let go."""
        if failure in ("tongs_dropped", "tongs_not_grasped"):
            self._let_go()
        return StepReport(call, False, failure.replace("_", " "))

    def tongs_skill(self, obj: str) -> StepReport:
        """The taught tongs skill on ``obj`` (the cake), in this room: lower the held tongs
        round the located object, squeeze through them until it is held, lift."""
        call = f"skill:tongs_pick({obj})"
        if obj not in self.bodies:
            return not_in_room(call, obj)
        tool = self.tool
        if tool is None:
            return StepReport(call, False, "the tongs are not in the hand")
        loc = self.located.get(obj)
        if loc is None:
            return StepReport(call, False, f"{obj} not located")
        half_x = half_extent_along_x(loc)  # across the pads (world x)
        failure = self._tool_run(tool, tool.pick_with_tongs, np.array(loc.position_world_m), half_x)
        if failure is not None:
            return self._tool_failed(call, failure)
        self.in_tongs = obj
        self._tongs_object_height_m = float(loc.top_z_m - self.cake_plate.floor_top_m)
        return StepReport(call, True, f"{obj} lifted in the tongs")

    def _release_from_tongs(self, call: str, name: str, target: str) -> StepReport:
        """Lower what the tongs hold onto the located plate and release it, keeping the tongs."""
        if target != "plate":
            return StepReport(call, False, f"the tongs put {name} only on a plate")
        seen = self.located.get("plate")  # the plate itself, never the table it is on
        plate = np.array(seen.position_world_m[:2]) if seen else self._locate_place("plate")
        if plate is None:
            return StepReport(call, False, "the human's plate was not seen")
        true_plate = tuple(self.world.pose(self.places["plate"])[0][:2])  # the judge's
        aim = np.array([plate[0], plate[1], 0.0])
        tool = self.tool
        failure = self._tool_run(
            tool, tool.release_onto, aim, self._tongs_object_height_m, true_plate
        )
        self.in_tongs = None
        if failure is not None:
            return self._tool_failed(call, failure)
        self.delivered.append(name)
        return StepReport(call, True, f"{name} released onto the human's plate, tongs kept")

    def _put_down_tongs(self, call: str) -> StepReport:
        """Back where they were first seen (below their holder, on the robot's table): lower the
        tongs until their tips are just above the table, open the hand, rise. Judged: the tongs
        rest on a table, out of the hand."""
        if self.tool is None:
            return StepReport(call, False, "the tongs are not in the hand")
        r = self.room
        tool, tc = self.tool, self.tongs.config
        # the tongs' tips hang this far below the fingers' pinch on their arms
        tips = tc.arm_length_m - tool.config.grasp_below_hinge_m
        pinch = tool.pinch_offset_m()
        spot = self.first_seen["tongs"][:2]
        above = np.array([*(spot - pinch[:2]), self.hand.position_m[2]])
        self._tool_run(tool, tool.move, ToolPhase.MOVE, above, 1.2, False)
        down = np.array([above[0], above[1], tips + r.tongs_down_clearance_m - pinch[2]])
        self._tool_run(tool, tool.move, ToolPhase.MOVE, down, 1.0, False)
        self.tool = None
        self.target = self.tongs.body
        self.watch = ObjectWatch(self.world, self.tongs.body, None)
        self._grasp = None  # the fingers open to their parked posture
        self.controller.reset()
        self.open_and_rise(Phase.RETREAT, (0.0, 0.0, 1.0), 0.12, 0.5, open_s=0.4)
        self.wait(Phase.RETREAT, 0.5)
        self.holding = None
        # the judge: out of the hand, resting on a table (standing on their tips, or lying)
        pos = np.array(self.tongs.hinge_pose()[0])
        hx, hy, _ = r.human_table_half_m
        cx, cy = r.human_table_xy_m
        on_human = abs(pos[0] - cx) < hx and abs(pos[1] - cy) < hy
        on_own = max(abs(pos[0]), abs(pos[1])) < self.world.config.table_half_extents_m[0]
        resting = 0.0 < pos[2] < tc.arm_length_m + 0.03
        touched = self.force_on_target_n > 0.0
        ok = (on_human or on_own) and resting and not touched
        where = (
            f"on the {'human' if on_human else 'robot'}'s table"
            if resting and (on_human or on_own)
            else f"at z {pos[2]:.2f} m"
        )
        return StepReport(call, bool(ok), where + (", still in the hand" if touched else ""))
