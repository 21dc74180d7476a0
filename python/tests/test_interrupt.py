"""Long computations release the interpreter's lock and stop on Ctrl-C."""

import signal
import subprocess
import sys
import textwrap
import threading
import time

import cempack

# A sweep of several seconds: every sample of state 4 at sixteen values.
# Python keeps SIGINT ignored when it starts with it ignored (as in a background job of a
# non-interactive shell, which some CI runners are): the child installs the handler Ctrl-C
# has in an interactive session, so the test sees the engine's answer to it either way.
LONG_SWEEP = textwrap.dedent(
    """
    import signal, sys, time
    import cempack
    signal.signal(signal.SIGINT, signal.default_int_handler)
    s = cempack.Scenario(state=4, samples="all")
    print("started", flush=True)
    t0 = time.monotonic()
    try:
        cempack.sweep(s, "c0", [0.2 + 0.1 * k for k in range(16)])
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(0)
    print(f"finished after {time.monotonic() - t0:.1f} s", flush=True)
    sys.exit(1)
    """
)


def test_keyboard_interrupt_stops_a_long_sweep_within_a_second():
    child = subprocess.Popen(
        [sys.executable, "-c", LONG_SWEEP],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert child.stdout.readline().strip() == "started"
        time.sleep(1.5)  # well inside the sweep
        assert child.poll() is None, "the sweep ended before the signal"
        t0 = time.monotonic()
        child.send_signal(signal.SIGINT)
        line = child.stdout.readline().strip()
        elapsed = time.monotonic() - t0
        child.wait(timeout=30)
    finally:
        if child.poll() is None:
            child.kill()
    assert line == "interrupted", (line, child.stderr.read())
    assert elapsed < 1.0, f"KeyboardInterrupt after {elapsed:.2f} s"
    assert child.returncode == 0


def test_a_solve_releases_the_interpreters_lock():
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=count)
    t.start()
    t0 = time.monotonic()
    try:
        cempack.solve(cempack.Scenario(state=4, samples="all"))
    finally:
        done.set()
        t.join()
    span = time.monotonic() - t0
    during = [x for x in ticks if t0 <= x <= t0 + span]
    # The other thread runs all along: at least a tick per 50 ms of the solve.
    assert len(during) >= span / 0.05, (len(during), span)


def test_solves_in_threads_give_the_same_result():
    out = {}

    def run(k):
        out[k] = cempack.solve(cempack.Scenario(c0=0.5)).bulk_pa

    threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out[0] == out[1] > 0
