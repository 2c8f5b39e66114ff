package org.pddls.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * Parser benchmark: our parser against PDDL4J 3.8.3 on generated problems (two shapes, 10k, 100k, 1M init
 * atoms) and the largest corpus problems, in one JVM. Every contender first parses every case once, untimed
 * ({@link Screening}); then the {@link Harness} times it. Prints a plain table and a linearity check. The
 * work runs on a thread with a large stack (the same for every contender) because PDDL4J's parser recurses
 * once per line of a typed list and otherwise silently loses the objects of large problems. See
 * pddls-bench/README.md.
 */
public final class ParserBenchmark {

  private static final String REFERENCE = "pddl4j-3.8.3";
  private static final PrintStream OUT = System.out;

  private ParserBenchmark() {}

  public static void main(String[] args) throws Exception {
    BenchOptions options;
    try {
      options = BenchOptions.parse(args);
    } catch (IllegalArgumentException e) {
      System.err.println("error: " + e.getMessage());
      System.exit(2);
      return;
    }
    // Before any PDDL4J class initialises its logger.
    Pddl4jLogging.silence();
    Throwable[] failure = new Throwable[1];
    Thread worker = new Thread(null, () -> {
      try {
        run(options);
      } catch (Throwable t) {
        failure[0] = t;
      }
    }, "bench", options.stackMegabytes() << 20);
    worker.start();
    worker.join();
    if (failure[0] != null) {
      failure[0].printStackTrace();
      System.exit(1);
    }
  }

  private static void run(BenchOptions options) throws Exception {
    printEnvironment(options);
    boolean temporary = options.work() == null;
    Path work = temporary ? Files.createTempDirectory("pddls-bench-") : options.work();
    try {
      List<ParserContender> contenders = contenders(options);
      Screening screening = new Screening(contenders, options.maxParseMillis(), options.stackMegabytes() << 20, OUT);
      ProblemGenerator generator = new ProblemGenerator(work);
      List<List<BenchCase>> families = new ArrayList<>();
      List<BenchCase> cases = new ArrayList<>();
      for (ProblemShape shape : options.shapes()) {
        List<BenchCase> family = new ArrayList<>();
        for (int atoms : options.sizes()) {
          OUT.printf(Locale.ROOT, "screening %s %,d atoms ...%n", shape.label(), atoms);
          family.add(screening.screen(generator.generate(shape, atoms), shape.label()));
        }
        families.add(family);
        cases.addAll(family);
      }
      for (BenchCase c : corpusCases(options)) {
        cases.add(screening.screen(c, null));
      }

      Harness harness = new Harness(options.harness());
      List<Outcome> outcomes = new ArrayList<>();
      for (BenchCase c : cases) {
        List<ParserContender> measured = new ArrayList<>();
        for (ParserContender p : contenders) {
          String why = screening.rejection(p, c);
          if (why == null) {
            measured.add(p);
          } else {
            outcomes.add(Outcome.failed(p.name(), c, why));
          }
        }
        if (!measured.isEmpty()) {
          OUT.printf(Locale.ROOT, "measuring %s on %s ...%n",
              measured.stream().map(ParserContender::name).toList(), c.name());
          harness.measure(measured, c).forEach(m -> outcomes.add(Outcome.measured(m)));
        }
      }
      OUT.println();
      ResultTable table = new ResultTable(outcomes,
          contenders.stream().map(ParserContender::name).toList(), REFERENCE);
      table.print(OUT);
      for (List<BenchCase> family : families) {
        table.printLinearity(OUT, family);
      }
    } finally {
      if (temporary) {
        deleteTree(work);
      }
    }
  }

  private static List<ParserContender> contenders(BenchOptions options) {
    List<ParserContender> all =
        List.of(PddlsContender.parseOnly(), PddlsContender.parseAndCheck(), new Pddl4jContender());
    return all.stream().filter(c -> options.only().isEmpty() || options.only().contains(c.name())).toList();
  }

  private static List<BenchCase> corpusCases(BenchOptions options) throws IOException {
    if (options.corpusFiles() <= 0) {
      return List.of();
    }
    if (options.corpus() == null) {
      OUT.println("no corpus folder given (argument or -Dpddls.corpus): generated problems only");
      return List.of();
    }
    if (!Files.isRegularFile(options.corpus().resolve("MANIFEST.tsv"))) {
      OUT.println("no MANIFEST.tsv in " + options.corpus() + ": generated problems only");
      return List.of();
    }
    return CorpusCases.largest(options.corpus(), options.corpusFiles());
  }

  private static void printEnvironment(BenchOptions o) {
    Runtime rt = Runtime.getRuntime();
    OUT.printf(Locale.ROOT, "java %s (%s), %d cpus, max heap %d MB, bench thread stack %d MB%n",
        System.getProperty("java.version"), System.getProperty("java.vm.name"), rt.availableProcessors(),
        rt.maxMemory() >> 20, o.stackMegabytes());
    OUT.printf(Locale.ROOT, "warm-up >= %d iterations and >= %d ms, %d measured iterations (>= %d ms each), "
        + "single-parse limit %d ms%n", o.harness().warmupIterations(), o.harness().warmupMillis(),
        o.harness().iterations(), o.harness().minIterationMillis(), o.maxParseMillis());
  }

  private static void deleteTree(Path root) throws IOException {
    try (Stream<Path> files = Files.walk(root)) {
      for (Path p : files.sorted(Comparator.reverseOrder()).toList()) {
        Files.deleteIfExists(p);
      }
    }
  }
}
