package org.pddls.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import picocli.CommandLine;

/**
 * The training run of the {@code pddls} launcher's class cache (a static AppCDS archive made from the class
 * list of this run, or JDK 25's AOT cache made with {@code -XX:AOTCacheOutput}): it goes through every command
 * on the paper's pegs and holes (bundled in {@code org/pddls/cli/cds/}), also as a plan query over a skill
 * repository made from it, so the archive holds the classes of picocli, the parser, Titanium, Jena, TDB2, the
 * OWL API and HermiT that real runs load; later runs map them instead of reading, inflating and verifying them
 * from the jar. Not a subcommand: the launcher calls this class directly. Output is discarded; the exit code
 * is 0 when every command ran as expected (otherwise the launcher drops the archive).
 */
public final class CdsTraining {

  private static final String[] FILES = {"domain.pddls", "problem.pddls", "knowledge.ttl", "objects.ttl"};

  private CdsTraining() {}

  public static void main(String[] args) throws IOException {
    Path dir = Files.createTempDirectory("pddls-cds-");
    int failed;
    try {
      for (String f : FILES) {
        try (InputStream in = CdsTraining.class.getResourceAsStream("cds/" + f)) {
          Files.copy(in, dir.resolve(f));
        }
      }
      String d = dir.resolve("domain.pddls").toString();
      String p = dir.resolve("problem.pddls").toString();
      String kb = dir.resolve("knowledge.ttl").toString();
      String objects = dir.resolve("objects.ttl").toString();
      List<String[]> runs = new ArrayList<>();
      runs.add(new String[] {"--help"});
      runs.add(new String[] {"check", d, p});
      for (String format : List.of("pddl", "json", "jsonld", "turtle")) {
        runs.add(new String[] {"convert", p, "--to", format});
      }
      runs.add(new String[] {"resolve", "--domain", d, "--problem", p, "--kb", kb, "--kb", objects, "--out",
          dir.resolve("out").toString()});
      runs.add(new String[] {"ask", "--kb", kb, "--kb", objects, "--domain", d, "--problem", p,
          "(insertable CylindricalPillar_1 CylindricalHole_4)"});
      // The README's first command: resolve, plan with the embedded planner, print the plan's IRIs.
      runs.add(new String[] {"plan", "--domain", d, "--problem", p, "--kb", kb, "--kb", objects, "--format",
          "jsonld", "--quiet"});
      // A plan query over a skill repository: TDB2, the catalog's queries and the selection.
      String repo = dir.resolve("repository").toString();
      runs.add(new String[] {"repo", "add", "--repo", repo, d, kb, objects});
      runs.add(new String[] {"repo", "list", "--repo", repo});
      runs.add(new String[] {"resolve", "--repo", repo, "--problem", p, "--out", dir.resolve("out-repo").toString()});
      runs.add(new String[] {"plan", "--repo", repo, "--problem", p, "--quiet"});
      failed = 0;
      for (String[] run : runs) {
        CommandLine cli = PddlsCommand.commandLine(Map.of());
        cli.setOut(new PrintWriter(Writer.nullWriter()));
        cli.setErr(new PrintWriter(Writer.nullWriter()));
        failed += cli.execute(run) == ExitCodes.OK ? 0 : 1;
      }
    } finally {
      deleteTree(dir);
    }
    System.exit(failed == 0 ? 0 : 1);
  }

  private static void deleteTree(Path root) {
    try (Stream<Path> files = Files.walk(root)) {
      files.sorted(Comparator.reverseOrder()).forEach(f -> f.toFile().delete());
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
