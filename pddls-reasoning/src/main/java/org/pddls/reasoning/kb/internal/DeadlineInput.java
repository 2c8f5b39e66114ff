package org.pddls.reasoning.kb.internal;

import java.io.ByteArrayInputStream;
import java.io.FilterInputStream;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.owl.ReasoningTimeoutException;

/**
 * A document's bytes as a stream that stops the parser once the run's deadline has passed: every read asks
 * the deadline, so a parser (RIOT, Titanium, the OWL API) gives up within one buffer of the deadline; and a
 * writer's stream that stops the OWL API's Turtle writer the same way.
 */
final class DeadlineInput {

  /** Thrown inside the parser; the reader turns it into {@link #timedOut}. */
  static final class Expired extends RuntimeException {
    Expired() {
      super("the deadline passed", null, false, false);
    }
  }

  private DeadlineInput() {}

  static InputStream of(byte[] content, Deadline deadline) {
    InputStream in = new ByteArrayInputStream(content);
    if (!deadline.isBounded()) {
      return in;
    }
    return new FilterInputStream(in) {
      @Override
      public int read() {
        check();
        return ((ByteArrayInputStream) this.in).read();
      }

      @Override
      public int read(byte[] b, int off, int len) {
        check();
        // Small reads, so that the deadline is asked often however large the parser's buffer.
        return ((ByteArrayInputStream) this.in).read(b, off, Math.min(len, 64 * 1024));
      }

      private void check() {
        DeadlineInput.check(deadline);
      }
    };
  }

  /** {@code out} as a stream that stops the writer once the deadline has passed, as {@link #of} stops a reader. */
  static OutputStream output(OutputStream out, Deadline deadline) {
    if (!deadline.isBounded()) {
      return out;
    }
    return new FilterOutputStream(out) {
      @Override
      public void write(int b) throws IOException {
        check(deadline);
        out.write(b);
      }

      @Override
      public void write(byte[] b, int off, int len) throws IOException {
        check(deadline);
        out.write(b, off, len);
      }
    };
  }

  private static void check(Deadline deadline) {
    if (deadline.expired()) {
      throw new Expired();
    }
  }

  /** Whether {@code e} or a cause of it is the deadline passing (parsers wrap what their input throws). */
  static boolean isExpiry(Throwable e, Deadline deadline) {
    for (Throwable t = e; t != null; t = t.getCause()) {
      if (t instanceof Expired) {
        return true;
      }
    }
    return deadline.expired();
  }

  static ReasoningTimeoutException timedOut(String document, Deadline deadline) {
    return new ReasoningTimeoutException(Diagnostic.error(SourceSpan.NONE, "reasoning-timeout",
        "reading the knowledge (" + document + ") did not finish within " + deadline.budget().toMillis() + " ms",
        "raise the timeout or give less knowledge"));
  }
}
