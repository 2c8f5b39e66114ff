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
 * The training runs of the {@code pddls} launcher's class caches (a static AppCDS archive made from the class
 * list of a run, or JDK 25's AOT cache made with {@code -XX:AOTCacheOutput}), one per command family ({@link
 * ClassCache#family}): a JVM started with a cache loads every class in it, so a cache holding only what its
 * family's commands load starts them fastest. On the paper's pegs and holes (bundled in {@code
 * org/pddls/cli/cds/}):
 * <ul>
 *   <li>{@code core}: help, check, convert to every syntax, resolve and ask (the structural path);
 *   <li>{@code owl}: the same with knowledge that needs the OWL API and HermiT;
 *   <li>{@code plan}: plan with the embedded planner (the README's first command);
 *   <li>{@code repo}: a skill repository in TDB2 made from it, listed, and a plan query over it;
 *   <li>{@code all} (the default): all of them, for a single cache ({@code PDDLS_CDS_ARCHIVE}).
 * </ul>
 * Not a subcommand: the launcher calls this class directly. Output is discarded; the exit code is 0 when every
 * command ran as expected (otherwise the launcher drops the archive).
 */
public final class CdsTraining {

  private static final String[] FILES = {"domain.pddls", "problem.pddls", "knowledge.ttl", "objects.ttl"};

  /** Knowledge outside the structural fragment: the training loads the OWL API and HermiT with it. */
  private static final String NEEDS_HERMIT = """
      @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix shapes: <uri:cril/shapes#> .
      shapes:Shaped owl:equivalentClass [ a owl:Restriction ; owl:onProperty shapes:sectionShape ;
        owl:someValuesFrom shapes:SectionShape ] .
      """;

  private CdsTraining() {}

  public static void main(String[] args) throws IOException {
    String family = args.length > 0 ? args[0] : "all";
    Path dir = Files.createTempDirectory("pddls-cds-");
    int failed;
    try {
      for (String f : FILES) {
        try (InputStream in = CdsTraining.class.getResourceAsStream("cds/" + f)) {
          Files.copy(in, dir.resolve(f));
        }
      }
      Files.writeString(dir.resolve("hermit.ttl"), NEEDS_HERMIT);
      failed = 0;
      for (String[] run : runs(family, dir)) {
        CommandLine cli = PddlsCommand.commandLine(Map.of(), run[0]);
        cli.setOut(new PrintWriter(Writer.nullWriter()));
        cli.setErr(new PrintWriter(Writer.nullWriter()));
        failed += cli.execute(run) == ExitCodes.OK ? 0 : 1;
      }
    } finally {
      deleteTree(dir);
    }
    System.exit(failed == 0 ? 0 : 1);
  }

  private static List<String[]> runs(String family, Path dir) {
    String d = dir.resolve("domain.pddls").toString();
    String p = dir.resolve("problem.pddls").toString();
    String kb = dir.resolve("knowledge.ttl").toString();
    String objects = dir.resolve("objects.ttl").toString();
    boolean all = family.equals("all");
    List<String[]> runs = new ArrayList<>();
    boolean owl = family.equals("owl");
    if (all || owl || family.equals("core")) {
      String[] knowledge = owl ? new String[] {"--kb", kb, "--kb", objects, "--kb", dir.resolve("hermit.ttl").toString()}
          : new String[] {"--kb", kb, "--kb", objects};
      runs.add(new String[] {"--help"});
      runs.add(new String[] {"check", d, p});
      for (String format : List.of("pddl", "json", "jsonld", "turtle")) {
        runs.add(new String[] {"convert", p, "--to", format});
      }
      runs.add(concat(new String[] {"resolve", "--domain", d, "--problem", p, "--out", dir.resolve("out").toString()},
          knowledge));
      runs.add(concat(concat(new String[] {"ask", "--domain", d, "--problem", p}, knowledge),
          new String[] {"(insertable CylindricalPillar_1 CylindricalHole_4)"}));
      if (all) {
        runs.add(new String[] {"resolve", "--domain", d, "--problem", p, "--kb", kb, "--kb", objects, "--kb",
            dir.resolve("hermit.ttl").toString(), "--out", dir.resolve("out-hermit").toString()});
      }
    }
    if (all || family.equals("plan")) {
      // The README's first command: resolve, plan with the embedded planner, print the plan's IRIs.
      runs.add(new String[] {"plan", "--domain", d, "--problem", p, "--kb", kb, "--kb", objects, "--format",
          "jsonld", "--quiet"});
    }
    if (all || family.equals("repo")) {
      // A plan query over a skill repository: TDB2, the catalog's queries and the selection.
      String repo = dir.resolve("repository").toString();
      runs.add(new String[] {"repo", "add", "--repo", repo, d, kb, objects});
      runs.add(new String[] {"repo", "list", "--repo", repo});
      runs.add(new String[] {"resolve", "--repo", repo, "--problem", p, "--out", dir.resolve("out-repo").toString()});
      runs.add(new String[] {"plan", "--repo", repo, "--problem", p, "--quiet"});
    }
    if (runs.isEmpty()) {
      throw new IllegalArgumentException("no such family of commands: " + family);
    }
    return runs;
  }

  private static String[] concat(String[] a, String[] b) {
    String[] out = java.util.Arrays.copyOf(a, a.length + b.length);
    System.arraycopy(b, 0, out, a.length, b.length);
    return out;
  }

  private static void deleteTree(Path root) {
    try (Stream<Path> files = Files.walk(root)) {
      files.sorted(Comparator.reverseOrder()).forEach(f -> f.toFile().delete());
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
