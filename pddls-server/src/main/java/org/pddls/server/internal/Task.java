package org.pddls.server.internal;

import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.function.BiFunction;

/** A request waiting for or held by a worker: its work, its limits and, once done, its answer. */
final class Task {

  enum State { QUEUED, RUNNING, DONE }

  private final BiFunction<Warm, Call, Answer> work;
  private final Call call;
  private final CompletableFuture<Answer> answer = new CompletableFuture<>();
  private volatile State state = State.QUEUED;

  Task(Duration limit, BiFunction<Warm, Call, Answer> work) {
    this.call = new Call(limit);
    this.work = work;
  }

  Call call() {
    return call;
  }

  State state() {
    return state;
  }

  CompletableFuture<Answer> answer() {
    return answer;
  }

  void run(Warm warm) {
    if (call.cancelled()) {
      finish(PlanService.cancelled());
      return;
    }
    state = State.RUNNING;
    Answer a;
    try {
      a = work.apply(warm, call);
    } catch (RuntimeException e) {
      a = Answer.error(500, "error", "internal-error", String.valueOf(e.getMessage()));
    }
    finish(a);
  }

  void finish(Answer a) {
    state = State.DONE;
    answer.complete(a);
  }
}
