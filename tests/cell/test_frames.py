"""The frame system: is-a and relation inheritance, inverse upkeep, demons, methods."""
from __future__ import annotations

import pytest

from cell.errors import FrameLookupError, SlotError
from cell.frames import Frame, FrameSystem, Slot
from cell.model import load_cell_model
from cell.relations import Relation


@pytest.fixture(scope="module")
def model():
    return load_cell_model()


def test_is_a_inheritance_nearest_first(model):
    # scara_1 holds base_coordinate_system itself; applications comes from robot_component
    res = model.resolve("scara_1", "applications")
    assert res.owner == "robot_component" and res.via == ()
    assert model.get("scara_1", "applications") == ["assembly", "gluing"]
    assert model.ancestors("blearn_cell") == ["Assembly-Cell", "cell"]
    assert model.get("blearn_cell", "val_proc_ag") == ["robot"]


def test_agent_inherits_role_slots_through_plays(model):
    # Fig. 9: main_attributes of the role are visible in the agent
    assert model.get("blearn_robot", "current_tool") == "gripper_1"
    assert model.get("blearn_robot", "assembly_device") == "fixture_1"
    res = model.resolve("blearn_robot", "force_sensor")
    assert res.via == (("plays", "blearn_assembly_role"),)
    # a role slot that is not in main_attributes is not inherited
    with pytest.raises(FrameLookupError):
        model.resolve("blearn_robot", "tools_domain")


def test_agent_reaches_component_and_controller(model):
    # supported_by -> scara_1 (component_attributes, kept in the role as in Fig. 9)
    res = model.resolve("blearn_robot", "current_position")
    assert res.context == "scara_1" and res.via[0] == ("supported_by", "scara_1")
    # Fig. 10: the robot component inherits the controller's operations via controlled_by
    res = model.resolve("scara_1", "move_wc")
    assert res.slot.method is not None and res.via == (("controlled_by", "scara_ctrl_1"),)


def test_inverse_relations_are_kept_up_to_date(model):
    assert model.get("scara_ctrl_1", "controls") == ["scara_1"]
    assert model.get("blearn_assembly_role", "played_by") == ["blearn_robot"]
    fs = load_cell_model()
    fs.add_frame(Frame("scara_ctrl_2", is_a=["robot_ctrl_component"]))
    fs.set("scara_1", "controlled_by", "scara_ctrl_2")
    assert fs.get("scara_ctrl_2", "controls") == ["scara_1"]
    assert fs.get("scara_ctrl_1", "controls") == []      # the old inverse link is gone
    assert fs.resolve("scara_1", "move_wc").via == (("controlled_by", "scara_ctrl_2"),)


def test_transitive_relation_closure(model):
    assert model.related("tool_place_2", "located_in") == ["tool_magazine_1", "blearn_cell"]
    assert "jig_1" in model.related("blearn_cell", "contains")
    # intransitive relations give direct targets only
    assert model.related("blearn_robot", "supported_by") == ["scara_1"]


def test_plain_slot_writes_stay_local_and_shadow_defaults():
    fs = FrameSystem()
    fs.add_frame(Frame("gripper", slots={"fingers": Slot("fingers", default=2)}))
    fs.add_frame(Frame("gripper_1", is_a=["gripper"]))
    fs.add_frame(Frame("gripper_2", is_a=["gripper"]))
    assert fs.get("gripper_1", "fingers") == 2
    fs.set("gripper_1", "fingers", 3)
    assert fs.get("gripper_1", "fingers") == 3 and fs.get("gripper_2", "fingers") == 2


def test_unknown_frame_and_slot_are_key_errors(model):
    with pytest.raises(KeyError, match="no frame 'scara_9'"):
        model.get("scara_9", "speed")
    with pytest.raises(KeyError, match="has no slot 'colour'"):
        model.get("scara_1", "colour")


def test_cycles_in_relations_do_not_loop():
    fs = FrameSystem()
    fs.add_relation(Relation("plays", inverse="played_by", inherits=("x",)))
    fs.add_frame(Frame("a"))
    fs.add_frame(Frame("b"))
    fs.set("a", "plays", "b")
    fs.set("b", "plays", "a")
    with pytest.raises(FrameLookupError):
        fs.resolve("a", "x")


def test_describe_marks_inherited_slots(model):
    d = model.describe(["blearn_robot"])["frames"]["blearn_robot"]
    assert d["slots"]["current_tool"]["inherited"] is True
    assert d["slots"]["current_tool"]["via"] == ["plays:blearn_assembly_role"]
    assert d["slots"]["current_position"]["facets"]["if_read"] == "operational_server.GET_POSITION"
    assert d["relations"]["supported_by"] == ["scara_1"]


def test_method_slot_cannot_be_written(model):
    with pytest.raises(SlotError, match="is a method"):
        model.set("scara_1", "move_wc", 1)


def test_agent_reaches_the_controller_operations_through_its_component(model):
    # component_attributes lists controlled_by: the agent gets what that relation brings (Figs. 9, 10)
    res = model.resolve("blearn_robot", "move_wc")
    assert res.owner == "robot_ctrl_component" and res.context == "scara_ctrl_1"
    assert res.via == (("supported_by", "scara_1"), ("controlled_by", "scara_ctrl_1"))
    # but not what the component keeps to itself
    with pytest.raises(FrameLookupError):
        model.resolve("blearn_robot", "applications")


def test_lookups_follow_structural_changes():
    fs = load_cell_model()
    with pytest.raises(FrameLookupError):
        fs.get("blearn_robot", "tools_domain")
    # the role now passes tools_domain on: the (cached) lookup must see it
    role_main = fs.get("blearn_assembly_role", "main_attributes")
    fs.set("blearn_assembly_role", "main_attributes", role_main + ["tools_domain"])
    assert fs.get("blearn_robot", "tools_domain") == ["grippers", "screwdriver"]
    fs.set("blearn_robot", "plays", [])
    with pytest.raises(FrameLookupError):
        fs.get("blearn_robot", "current_tool")
    assert fs.get("blearn_assembly_role", "played_by") == []
