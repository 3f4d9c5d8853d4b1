"""fdem report's figures drawn side by side: each task (a figure, or the few
figures of one file) by one of J worker processes forked from the report, so
that numpy, matplotlib (Agg) and the folders already read come with them,
each handed the next task as it finishes one; a progress line on stderr as
they finish."""
import os
import pickle
import select
import signal
import struct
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


def send(fd, value):
    data = pickle.dumps(value)
    data = struct.pack("<Q", len(data)) + data
    while data:
        data = data[os.write(fd, data):]


def receive(fd):
    """The next value sent down fd, or EOFError when its writer has ended."""
    def exactly(n):
        data = b""
        while len(data) < n:
            chunk = os.read(fd, n - len(data))
            if not chunk:
                raise EOFError
            data += chunk
        return data
    return pickle.loads(exactly(struct.unpack("<Q", exactly(8))[0]))


def serve(perform, tasks, orders, answers):
    """A worker: performs the task numbers read from `orders` until it ends,
    sending back ("ok", result) or ("error", exception)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    while True:
        try:
            i = receive(orders)
        except EOFError:
            return
        try:
            answer = ("ok", perform(tasks[i][1]))
        except Exception as e:  # raised again by the report, which exits on it
            answer = ("error", e)
        try:
            send(answers, answer)
        except (pickle.PicklingError, TypeError, AttributeError):
            send(answers, ("error", RuntimeError(repr(answer[1]))))


class Worker:
    """A forked worker and the two pipes to it: orders (task numbers) and answers."""

    def __init__(self, perform, tasks, others):
        order_r, self.orders = os.pipe()
        self.answers, answer_w = os.pipe()
        sys.stdout.flush()
        sys.stderr.flush()
        self.pid = os.fork()
        if self.pid == 0:  # the earlier workers' pipes too, or they would never see an end
            for fd in [self.orders, self.answers] + [f for w in others
                                                     for f in (w.orders, w.answers)]:
                os.close(fd)
            try:
                serve(perform, tasks, order_r, answer_w)
            finally:
                os._exit(0)
        os.close(order_r)
        os.close(answer_w)
        self.task = None

    def give(self, i):
        self.task = i
        send(self.orders, i)

    def stop(self):
        if self.orders is not None:
            os.close(self.orders)
            self.orders = None

    def reap(self):
        self.stop()
        os.close(self.answers)
        os.waitpid(self.pid, 0)


def run_tasks(perform, tasks, jobs):
    """[perform(task) for _, task in tasks], by `jobs` processes forked from
    this one (in this one when jobs is 1 or there is one task); a task's
    exception is raised here once the workers have ended. tasks: (name for
    the progress line, task). Pipes and fork only: no named semaphores (which
    multiprocessing would create in /dev/shm, outside the report's folder)."""
    progress = Progress(len(tasks))
    results = [None] * len(tasks)
    try:
        if jobs <= 1 or len(tasks) <= 1:
            for i, (name, task) in enumerate(tasks):
                results[i] = perform(task)
                progress.step(name)
            return results
        workers = []
        for _ in range(min(jobs, len(tasks))):
            workers.append(Worker(perform, tasks, workers))
        pending = iter(range(len(tasks)))
        try:
            for w in workers:
                w.give(next(pending))
            busy = {w.answers: w for w in workers}
            while busy:
                for fd in select.select(list(busy), [], [])[0]:
                    w = busy[fd]
                    try:
                        status, value = receive(fd)
                    except EOFError:
                        raise RuntimeError(f"a report worker (pid {w.pid}) ended without "
                                           f"drawing {tasks[w.task][0]}")
                    if status == "error":
                        raise value
                    results[w.task] = value
                    progress.step(tasks[w.task][0])
                    i = next(pending, None)
                    if i is None:
                        w.stop()
                        del busy[fd]
                    else:
                        w.give(i)
        finally:
            for w in workers:
                w.reap()
        return results
    except BaseException:
        progress.clear()
        raise
