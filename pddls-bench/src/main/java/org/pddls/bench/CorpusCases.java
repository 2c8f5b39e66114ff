package org.pddls.bench;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Predicate;

/**
 * Picks problems of the IPC corpus, with their domains, from its {@code MANIFEST.tsv}: the largest (parser
 * benchmark) or those of some categories (planner benchmark).
 */
public final class CorpusCases {

  private CorpusCases() {}

  /**
   * The {@code count} largest problem files by size (ties by path, so the choice is stable), each with the
   * domain the manifest pairs it with. Columns used: id, category, domain, problem (paths relative to the
   * corpus folder); the first line is the header.
   */
  public static List<BenchCase> largest(Path corpus, int count) throws IOException {
    return pairs(corpus, category -> true).stream()
        .sorted(Comparator.comparingLong(BenchCase::problemBytes).reversed()
            .thenComparing(c -> c.problem().toString()))
        .limit(count)
        .toList();
  }

  /**
   * Every pair of the manifest whose category (second column) {@code categories} accepts, in manifest
   * order, named {@code id/problem-file}; a problem listed twice is taken once, missing files are skipped.
   */
  public static List<BenchCase> pairs(Path corpus, Predicate<String> categories) throws IOException {
    Path manifest = corpus.resolve("MANIFEST.tsv");
    Map<Path, BenchCase> byProblem = new LinkedHashMap<>();
    List<String> lines = Files.readAllLines(manifest, StandardCharsets.UTF_8);
    for (String line : lines.subList(1, lines.size())) {
      String[] cols = line.split("\t");
      if (cols.length < 4 || !categories.test(cols[1])) {
        continue;
      }
      Path domain = corpus.resolve(cols[2]);
      Path problem = corpus.resolve(cols[3]);
      if (Files.isRegularFile(domain) && Files.isRegularFile(problem)) {
        String name = cols[0] + "/" + problem.getFileName();
        byProblem.putIfAbsent(problem, BenchCase.of(name, domain, problem, -1));
      }
    }
    return List.copyOf(byProblem.values());
  }
}
