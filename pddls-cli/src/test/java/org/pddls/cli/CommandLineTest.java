package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;
import picocli.CommandLine.Command;

/** What every command shares: help with an example, version, usage errors, internal errors. */
class CommandLineTest {

  @ParameterizedTest(name = "pddls {0} --help")
  @ValueSource(strings = {"", "check", "convert"})
  void everyCommandHasHelpWithAnExample(String command) {
    CliRun r = command.isEmpty() ? CliRun.run("--help") : CliRun.run(command, "--help");
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.out().startsWith("Usage: pddls"), r::toString);
    assertTrue(r.out().contains("Example:\n  pddls " + (command.isEmpty() ? "" : command)), r::toString);
  }

  @Test
  void versionIsTheProjectVersion() {
    CliRun r = CliRun.run("--version");
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(Pattern.compile("^pddls \\d+\\.\\d+\\.\\d+").matcher(r.out()).find(), r::toString);
    assertFalse(r.out().contains("${"), r::toString);
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(
      delimiterString = "|",
      textBlock =
          """
          no command          | ''
          unknown command     | frobnicate
          unknown option      | check --frobnicate x.pddl
          check without files | check
          convert without to  | convert x.pddls
          """)
  void usageErrorsExitWithTwo(String what, String args) {
    CliRun r = CliRun.run(args.isEmpty() ? new String[0] : args.split(" "));
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("error:") && r.err().contains("Usage: pddls"), r::toString);
    assertEquals("", r.out(), r::toString);
  }

  @Test
  void internalErrorIsOneLineWithoutDebug() {
    CliRun r = CliRun.runWith("boom", new Boom(), "boom");
    assertEquals(1, r.exitCode(), r::toString);
    assertTrue(r.err().startsWith("internal error: IllegalStateException: kaboom\n"), r::toString);
    assertFalse(r.err().contains("\tat "), r::toString);
  }

  @Test
  void internalErrorShowsTheStackTraceWithDebug() {
    CliRun option = CliRun.runWith("boom", new Boom(), "boom", "--debug");
    assertEquals(1, option.exitCode(), option::toString);
    assertTrue(option.err().contains("\tat org.pddls.cli.CommandLineTest$Boom"), option::toString);

    CliRun env = CliRun.run(Map.of("PDDLS_DEBUG", "1"), "boom", new Boom(), "boom");
    assertEquals(1, env.exitCode(), env::toString);
    assertTrue(env.err().contains("\tat org.pddls.cli.CommandLineTest$Boom"), env::toString);
  }

  @Test
  void inputExceptionIsBadInputAndPrintsItsDiagnostics() {
    CliRun r = CliRun.runWith("bad", new Bad(), "bad");
    assertEquals(2, r.exitCode(), r::toString);
    assertEquals("f.pddl:3:4: error: nope (fix it) [test]\n", r.err(), r::toString);
  }

  @Command(name = "boom")
  static final class Boom extends CliCommand {
    @Override
    protected int run(Reporter reporter) {
      throw new IllegalStateException("kaboom");
    }
  }

  @Command(name = "bad")
  static final class Bad extends CliCommand {
    @Override
    protected int run(Reporter reporter) {
      throw new InputException(Diagnostic.error(SourceSpan.at("f.pddl", 3, 4), "test", "nope", "fix it"));
    }
  }
}
