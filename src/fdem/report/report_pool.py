"""fdem report's figures drawn side by side: each task (a figure, or the few
figures of one file) in a process of its own, forked from the report so that
numpy, matplotlib (Agg) and the folders already read come with it; a
progress line on stderr as they finish."""
import concurrent.futures
import multiprocessing
import os
import sys
import time


def default_jobs():
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


class Progress:
    """"fdem report: 12/140 figures" on stderr: on a terminal one line
    rewritten in place as each finishes (cleared if the report stops on an
    error, which then stays its only line); otherwise a line every
    EVERY_S seconds, so that a short report, or one that stops at once on a
    bad file, says nothing but its result."""

    EVERY_S = 5.0

    def __init__(self, total):
        self.total, self.done = total, 0
        self.start = self.said = time.monotonic()
        self.tty = sys.stderr.isatty()

    def step(self, name):
        self.done += 1
        now = time.monotonic()
        if self.tty:
            end = "\n" if self.done == self.total else ""
            print(f"\rfdem report: {self.done}/{self.total} figures ({name})\033[K", end=end,
                  file=sys.stderr, flush=True)
        elif now - self.said >= self.EVERY_S:
            self.said = now
            print(f"fdem report: {self.done}/{self.total} figures, {now - self.start:.0f} s",
                  file=sys.stderr, flush=True)

    def clear(self):
        if self.tty and self.done < self.total:
            print("\r\033[K", end="", file=sys.stderr, flush=True)


def run_tasks(perform, tasks, jobs):
    """[perform(task) for task in tasks], by `jobs` processes (in this one
    when jobs is 1 or there is one task); a task's exception is raised here,
    the tasks not yet started cancelled. tasks: (name for the progress line,
    argument)."""
    progress = Progress(len(tasks))
    results = [None] * len(tasks)
    try:
        if jobs <= 1 or len(tasks) <= 1:
            for i, (name, task) in enumerate(tasks):
                results[i] = perform(task)
                progress.step(name)
            return results
        context = multiprocessing.get_context("fork")
        with concurrent.futures.ProcessPoolExecutor(min(jobs, len(tasks)),
                                                    mp_context=context) as pool:
            futures = {pool.submit(perform, task): (i, name)
                       for i, (name, task) in enumerate(tasks)}
            try:
                for future in concurrent.futures.as_completed(futures):
                    i, name = futures[future]
                    results[i] = future.result()
                    progress.step(name)
            except BaseException:
                pool.shutdown(wait=True, cancel_futures=True)
                raise
        return results
    except BaseException:
        progress.clear()
        raise
