package org.pddls.cli;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.pddls.core.diag.Deadline;

/**
 * Opening a special file for writing within a deadline. Opening a FIFO blocks until a process opens it for
 * reading, and Java has no non-blocking open, so the open runs on a thread of its own while the command
 * waits at most until its deadline (without one, as long as shell redirection would, saying after a second
 * what it waits for); a stream opened after the command gave up is closed at once (its reader sees an empty
 * stream), never written.
 */
final class SpecialFiles {

  private SpecialFiles() {}

  /** How long an unbounded open waits before it says why the command has not ended. */
  private static final long NOTICE_NANOS = TimeUnit.SECONDS.toNanos(1);

  /** The open stream, or null when the deadline passed first; {@code waiting} runs once if the open blocks. */
  static OutputStream openForWriting(Path file, Deadline deadline, Runnable waiting) throws IOException {
    CompletableFuture<OutputStream> opening = new CompletableFuture<>();
    Thread opener = new Thread(() -> {
      try {
        OutputStream out = Files.newOutputStream(file, StandardOpenOption.WRITE);
        if (!opening.complete(out)) {
          out.close();
        }
      } catch (IOException | RuntimeException e) {
        opening.completeExceptionally(e);
      }
    }, "pddls-open-" + file.getFileName());
    opener.setDaemon(true);
    opener.start();
    try {
      try {
        return opening.get(Math.min(NOTICE_NANOS, Math.max(0, deadline.remaining().toNanos())), TimeUnit.NANOSECONDS);
      } catch (TimeoutException e) {
        if (deadline.expired()) {
          throw e;
        }
        waiting.run();
        return deadline.isBounded()
            ? opening.get(Math.max(0, deadline.remaining().toNanos()), TimeUnit.NANOSECONDS)
            : opening.get();
      }
    } catch (TimeoutException e) {
      return abandon(opening);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      abandon(opening);
      throw new InterruptedIOException("interrupted while opening " + file);
    } catch (ExecutionException e) {
      Throwable cause = e.getCause();
      if (cause instanceof IOException io) {
        throw io;
      }
      throw new UncheckedIOException(new IOException(cause));
    }
  }

  /** Gives up the open; when it won the race after all, its stream is the answer. */
  private static OutputStream abandon(CompletableFuture<OutputStream> opening) {
    if (opening.complete(null)) {
      return null;
    }
    try {
      return opening.getNow(null);
    } catch (java.util.concurrent.CompletionException e) {
      return null;
    }
  }
}
