"""The one declaration of which keys of the ``pointing`` block each of the stage's rules passes
its study (``studies.pointing_keys``): each set is exactly what its study reads, the rules take
their params from it, and every key of the block reaches a rule."""

import pytest

from studies import pointing as pointing_chapter
from studies import pointing_control, pointing_feedback, pointing_keys, pointing_stability
from tests.pointing_util import BLOCK, LIGHT_SPEED, PRINTED, STANDARD_ATMOSPHERE, ReadKeys
from tests.snakemake_rules import rule_table


def keys_read_by_feedback(block):
    pointing_feedback.run(pointing_feedback.build_inputs(block))


def keys_read_by_control(block):
    pointing_control.run(pointing_control.build_inputs(block, PRINTED))


def keys_read_by_stability(block):
    pointing_stability.run(pointing_stability.build_inputs(block, PRINTED))


def keys_read_by_chapter(block):
    pointing_chapter.run(
        pointing_chapter.build_inputs(block, PRINTED, LIGHT_SPEED, *STANDARD_ATMOSPHERE)
    )


STUDIES = {
    "pointing": keys_read_by_chapter,
    "pointing_feedback": keys_read_by_feedback,
    "pointing_control": keys_read_by_control,
    "pointing_stability": keys_read_by_stability,
}


@pytest.mark.parametrize("rule", sorted(STUDIES))
def test_a_rules_declared_keys_are_exactly_what_its_study_reads(rule):
    recording = ReadKeys(BLOCK)  # the whole block: a key read beyond the declaration shows
    STUDIES[rule](recording)
    declared = set(pointing_keys.RULE_KEYS[rule]) - set(pointing_keys.UNREAD_KEYS)
    assert recording.read == declared, (
        f"read, not declared: {sorted(recording.read - declared)}; "
        f"declared, not read: {sorted(declared - recording.read)}"
    )


def test_the_unread_keys_are_read_by_no_study():
    for rule, study in STUDIES.items():
        recording = ReadKeys(BLOCK)
        study(recording)
        assert not recording.read & set(pointing_keys.UNREAD_KEYS), rule


def test_the_recording_mapping_sees_a_read_and_a_full_iteration():
    """Negative control of the check above: a study reading one key more is caught."""
    recording = ReadKeys({"a": 1, "b": 2})
    recording["a"]
    assert recording.read == {"a"}
    dict(recording.items())
    assert recording.read == {"a", "b"}


def test_the_rules_take_their_params_from_the_declaration():
    table = rule_table()
    for rule, keys in pointing_keys.RULE_KEYS.items():
        assert table[rule]["params"]["cfg"] == sorted(keys), rule


def test_every_key_of_the_block_reaches_a_rule_and_sharing_is_declared():
    declared = pointing_keys.RULE_KEYS
    assert set().union(*map(set, declared.values())) == set(BLOCK)
    for keys in declared.values():
        assert len(set(keys)) == len(keys)
    shared = {
        key
        for rule, keys in declared.items()
        for other, more in declared.items()
        if rule < other
        for key in set(keys) & set(more)
    }
    assert shared == {
        *pointing_keys.ORBIT_KEYS,
        *pointing_keys.CHAPTER_SHARED_CONTROL_KEYS,
        *pointing_keys.CHAPTER_SHARED_STABILITY_KEYS,
    }
    # the feedback study shares nothing: its keys re-run its rule alone
    assert not set(pointing_keys.FEEDBACK_KEYS) & shared


def test_rule_block_keeps_the_blocks_order_and_only_the_rules_keys():
    block = pointing_keys.rule_block(BLOCK, "pointing_feedback")
    assert list(block) == [key for key in BLOCK if key in pointing_keys.FEEDBACK_KEYS]
    assert all(block[key] == BLOCK[key] for key in block)
