"""utils/hardware.py: each training process adds one entry (card, env-steps, seconds) to the
ledger it resumed, and the ledger adds up per card in the order the cards first trained."""

from humanoid_gym.utils.hardware import HardwareLedger, card_name, env_steps_per_card


def test_a_resumed_ledger_keeps_the_earlier_chunks_and_adds_this_process():
    ledger = HardwareLedger("cpu")
    ledger.resume_from({"hardware": [{"card": "NVIDIA H200", "env_steps": 1000, "seconds": 60.0}]}, env_steps_before=1000)
    ledger.start()
    entries = ledger.entries(1500)
    assert entries[0] == {"card": "NVIDIA H200", "env_steps": 1000, "seconds": 60.0}
    assert entries[1]["card"] == card_name("cpu") and entries[1]["env_steps"] == 500 and entries[1]["seconds"] >= 0
    assert ledger.entries(1700)[1]["env_steps"] == 200 + 500  # this process's entry grows, no new one


def test_a_checkpoint_from_before_the_ledger_starts_it():
    ledger = HardwareLedger("cpu")
    ledger.resume_from({"env_steps": 300}, env_steps_before=300)  # no `hardware` in its infos
    assert [e["env_steps"] for e in ledger.entries(400)] == [100]


def test_env_steps_add_up_per_card_in_first_trained_order():
    entries = [{"card": "B", "env_steps": 1}, {"card": "A", "env_steps": 2}, {"card": "B", "env_steps": 3}]
    assert list(env_steps_per_card(entries).items()) == [("B", 4), ("A", 2)]
