package org.pddls.bench;

import static org.pddls.bench.OptionValues.value;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * Command line of {@link ParserBenchmark}: {@code [CORPUS_DIR] [--sizes 10000,100000,1000000] [--corpus-files 5]
 * [--shapes sparse,dense] [--iterations 5] [--warmup-ms 3000] [--warmup-iterations 2]
 * [--only pddls,pddls+check,pddl4j-3.8.3] [--max-parse-ms 20000] [--stack-mb 1024] [--work DIR]}. The corpus folder may also come from the system property {@code pddls.corpus}; without
 * {@code --work}, problems go to a fresh temporary folder that is deleted at the end.
 */
public record BenchOptions(Path corpus, List<ProblemShape> shapes, List<Integer> sizes, int corpusFiles,
    HarnessSettings harness, List<String> only, Path work, long maxParseMillis, long stackMegabytes) {

  public static BenchOptions parse(String[] args) {
    String corpus = System.getProperty("pddls.corpus");
    List<Integer> sizes = List.of(10_000, 100_000, 1_000_000);
    int corpusFiles = 5;
    HarnessSettings h = HarnessSettings.DEFAULT;
    List<String> only = List.of();
    Path work = null;
    List<ProblemShape> shapes = List.of(ProblemShape.values());
    long maxParseMillis = 20_000;
    long stackMegabytes = 1024;
    for (int i = 0; i < args.length; i++) {
      String a = args[i];
      switch (a) {
        case "--sizes" -> sizes = ints(value(args, ++i, a));
        case "--corpus-files" -> corpusFiles = Integer.parseInt(value(args, ++i, a));
        case "--iterations" -> h = new HarnessSettings(h.warmupIterations(), h.warmupMillis(),
            Integer.parseInt(value(args, ++i, a)), h.minIterationMillis());
        case "--warmup-ms" -> h = new HarnessSettings(h.warmupIterations(),
            Long.parseLong(value(args, ++i, a)), h.iterations(), h.minIterationMillis());
        case "--warmup-iterations" -> h = new HarnessSettings(Integer.parseInt(value(args, ++i, a)),
            h.warmupMillis(), h.iterations(), h.minIterationMillis());
        case "--only" -> only = List.of(value(args, ++i, a).split(","));
        case "--work" -> work = Path.of(value(args, ++i, a));
        case "--shapes" -> shapes = Stream.of(value(args, ++i, a).split(","))
            .map(x -> ProblemShape.valueOf(x.trim().toUpperCase(Locale.ROOT))).toList();
        case "--max-parse-ms" -> maxParseMillis = Long.parseLong(value(args, ++i, a));
        case "--stack-mb" -> stackMegabytes = Long.parseLong(value(args, ++i, a));
        default -> {
          if (a.startsWith("--")) {
            throw new IllegalArgumentException("unknown option " + a);
          }
          corpus = a;
        }
      }
    }
    if (h.iterations() < 1) {
      throw new IllegalArgumentException("--iterations must be at least 1");
    }
    return new BenchOptions(corpus == null || corpus.isBlank() ? null : Path.of(corpus), shapes, sizes,
        corpusFiles, h, only, work, maxParseMillis, stackMegabytes);
  }

  private static List<Integer> ints(String csv) {
    List<Integer> out = new ArrayList<>();
    for (String s : csv.split(",")) {
      out.add(Integer.parseInt(s.trim().replace("_", "")));
    }
    return out;
  }
}
