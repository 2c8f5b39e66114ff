package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code main} builds the command line with only the subcommand its first argument names: what that prints
 * and returns must be what the command line with every subcommand prints and returns.
 */
class SubcommandSelectionTest {

  @TempDir Path dir;

  private static CliRun run(CommandLine cli, String... args) {
    StringWriter out = new StringWriter();
    StringWriter err = new StringWriter();
    cli.setOut(new PrintWriter(out, true));
    cli.setErr(new PrintWriter(err, true));
    int code = cli.execute(args);
    return new CliRun(code, out.toString(), err.toString());
  }

  private static void sameAsWithAll(String... args) {
    CliRun all = run(PddlsCommand.commandLine(Map.of()), args);
    CliRun one = run(PddlsCommand.commandLine(Map.of(), args.length > 0 ? args[0] : null), args);
    assertEquals(all, one, () -> String.join(" ", args));
  }

  @Test
  void aNamedSubcommandGivesTheSameOutputAndExitCodes() throws IOException {
    Path bad = Files.writeString(dir.resolve("bad.pddl"), "(define (domain d)\n  (:action a :parameters (?x\n");
    List<String> resolve = new ArrayList<>(List.of("resolve", "--out", dir.resolve("out").toString()));
    resolve.addAll(Fixtures.example("stacking"));
    sameAsWithAll("check", bad.toString());
    sameAsWithAll("check", Fixtures.path("pegs-and-holes", "domain.pddls"));
    sameAsWithAll("convert", "--help");
    sameAsWithAll("resolve", "--no-such-option");
    sameAsWithAll("plan");
    sameAsWithAll("validate");
    sameAsWithAll("ask", "--kb");
    sameAsWithAll(resolve.toArray(String[]::new));
  }

  @Test
  void otherFirstArgumentsGetEveryCommand() {
    CommandLine none = PddlsCommand.commandLine(Map.of(), null);
    assertEquals(List.of("check", "convert", "ask", "resolve", "plan", "validate", "repo", "serve", "help"),
        List.copyOf(none.getSubcommands().keySet()));
    for (String first : new String[] {"help", "--help", "--version", "resolv", "--debug"}) {
      assertEquals(9, PddlsCommand.commandLine(Map.of(), first).getSubcommands().size(), first);
    }
    assertEquals(List.of("resolve"), List.copyOf(PddlsCommand.commandLine(Map.of(), "resolve").getSubcommands().keySet()));
    sameAsWithAll("help", "convert");
    sameAsWithAll("--help");
    sameAsWithAll("resolv");
    sameAsWithAll();
    assertEquals(2, run(PddlsCommand.commandLine(Map.of(), "resolv"), "resolv").exitCode());
  }
}
