"""The progress line: counts, time per item and ETA; rewritten in place on a terminal, plain lines
(no control characters) anywhere else."""

import io

from humanoid_gym.utils.progress import Progress, duration


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


class Terminal(io.StringIO):
    def isatty(self):
        return True


def run(stream, every_s=5.0):
    clock = Clock()
    progress = Progress(100, "video", every_s=every_s, stream=stream, clock=clock)
    for done in range(1, 41):
        clock.now = 0.5 * done  # half a second an item
        progress.update(done)
    progress.finish(40)
    return stream.getvalue()


def test_off_a_terminal_each_report_is_a_plain_line():
    out = run(io.StringIO())
    lines = out.splitlines()
    # the first item at once (what one costs), then every 5 s (10 items), then the final count
    assert lines == [
        "video: 1/100 frames, 0.50 s each, ETA 50s",
        "video: 11/100 frames, 0.50 s each, ETA 44s",
        "video: 21/100 frames, 0.50 s each, ETA 40s",
        "video: 31/100 frames, 0.50 s each, ETA 34s",
        "video: 40/100 frames, 0.50 s each, ETA 30s",
    ]
    assert "\r" not in out and "\x1b" not in out


def test_on_a_terminal_the_line_is_rewritten_in_place():
    out = run(Terminal())
    assert out.count("\n") == 1 and out.endswith("\n")
    assert out.count("\r") == 5 and out.rstrip().endswith("video: 40/100 frames, 0.50 s each, ETA 30s")


def test_a_quiet_loop_reports_only_once_it_has_run_longer_than_quiet_s():
    def loop(seconds_each):
        clock, stream = Clock(), io.StringIO()
        progress = Progress(10, "rollouts", unit="rollouts", every_s=15.0, stream=stream, clock=clock, quiet_s=10.0)
        for done in range(1, 11):
            clock.now = seconds_each * done
            progress.update(done)
        progress.finish()
        return stream.getvalue().splitlines()

    assert loop(0.5) == []  # 5 s in all: nothing said
    assert loop(4.0) == ["rollouts: 3/10 rollouts, 4.00 s each, ETA 28s",
                         "rollouts: 7/10 rollouts, 4.00 s each, ETA 12s",
                         "rollouts: 10/10 rollouts, 4.00 s each, 40s in all"]


def test_a_finished_run_says_how_long_it_took():
    clock = Clock()
    stream = io.StringIO()
    progress = Progress(3, "video", stream=stream, clock=clock)
    clock.now = 200.0
    progress.finish()
    assert stream.getvalue() == "video: 3/3 frames, 1m07s each, 3m20s in all\n"


def test_durations():
    assert [duration(s) for s in (0.4, 42, 185, 3725)] == ["0s", "42s", "3m05s", "1h02m"]


def test_a_ctrl_c_in_the_rollouts_ends_the_progress_line():
    import pytest

    from humanoid_gym.evaluation.rollouts import _line_ended_on_interrupt

    class Tty(io.StringIO):
        def isatty(self):
            return True

    out = Tty()
    progress = Progress(10, "rollouts", stream=out, clock=iter(range(100)).__next__)
    progress.update(1)  # an in-place line, no newline yet
    with pytest.raises(KeyboardInterrupt), _line_ended_on_interrupt(progress):
        raise KeyboardInterrupt
    assert out.getvalue().endswith("\n")
