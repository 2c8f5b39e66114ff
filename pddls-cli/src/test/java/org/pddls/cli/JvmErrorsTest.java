package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import picocli.CommandLine.Command;

/** A JVM error reaching the CLI is one line and exit 1; the stack trace only with --debug. */
class JvmErrorsTest {

  @Test
  void stackOverflowIsOneLine() {
    CliRun r = CliRun.runWith("deep", new Deep(), "deep");
    assertEquals(1, r.exitCode(), r::toString);
    assertTrue(r.err().startsWith("internal error: stack overflow: the input is nested too deeply"), r::toString);
    assertEquals(1, r.err().lines().count(), r::toString);
  }

  @Test
  void outOfMemoryIsOneLineNamingTheRemedies() {
    CliRun r = CliRun.runWith("big", new Big(), "big");
    assertEquals(1, r.exitCode(), r::toString);
    assertTrue(r.err().startsWith("internal error: out of memory (raise -Xmx"), r::toString);
    assertTrue(r.err().contains("--max-input-size"), r::toString);
    assertFalse(r.err().contains("\tat "), r::toString);
  }

  @Test
  void debugShowsTheTrace() {
    CliRun r = CliRun.runWith("deep", new Deep(), "deep", "--debug");
    assertEquals(1, r.exitCode(), r::toString);
    assertTrue(r.err().contains("java.lang.StackOverflowError") && r.err().contains("\tat "), r::toString);
  }

  @Command(name = "deep")
  static final class Deep extends CliCommand {
    @Override
    protected int run(Reporter reporter) {
      return recurse(0);
    }

    private static int recurse(int depth) {
      return recurse(depth + 1) + 1;
    }
  }

  @Command(name = "big")
  static final class Big extends CliCommand {
    @Override
    protected int run(Reporter reporter) {
      throw new OutOfMemoryError("Java heap space");
    }
  }
}
