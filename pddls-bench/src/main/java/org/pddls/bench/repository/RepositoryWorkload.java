package org.pddls.bench.repository;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * A generated skill repository: {@code domains} vendor domains of {@code skills} skills each. Predicates mix
 * 200 shared IRIs ({@code http://example.org/shared#sN}, used by many vendors) with vendor-specific ones; a
 * chain of 20 shared predicates {@code chain:c0 ... c19} is added by one skill each, spread over the vendors,
 * so that the problem's goal {@code (c0 x1)} makes about 20 skills relevant (plus the primary domain's own).
 */
final class RepositoryWorkload {

  static final int CHAIN = 20;
  private static final int SHARED = 200;

  private RepositoryWorkload() {}

  static List<Path> writeDomains(Path folder, int domains, int skills) throws IOException {
    Files.createDirectories(folder);
    List<Path> out = new ArrayList<>();
    for (int d = 0; d < domains; d++) {
      Path f = folder.resolve(String.format("vendor-%05d.pddls", d));
      Files.writeString(f, domain(d, domains, skills));
      out.add(f);
    }
    return out;
  }

  private static String domain(int d, int domains, int skills) {
    StringBuilder ctx = new StringBuilder();
    StringBuilder preds = new StringBuilder();
    StringBuilder actions = new StringBuilder();
    ctx.append("    v - http://vendor-").append(d).append(".example/skills#\n")
        .append("    s - http://example.org/shared#\n    chain - http://example.org/chain#\n")
        .append("    vendor-").append(d).append(" - v:domain\n    item - s:Item\n");
    java.util.Set<String> declared = new java.util.LinkedHashSet<>();
    for (int k = 0; k < skills; k++) {
      int chainIndex = k * domains + d;
      String pre;
      String add;
      if (chainIndex < CHAIN) {
        add = "c" + chainIndex;
        pre = chainIndex + 1 < CHAIN ? "c" + (chainIndex + 1) : "start";
      } else {
        // Noise: shared predicates for about half the skills, vendor-specific for the rest.
        int h = (d * 31 + k * 17) % SHARED;
        pre = (k % 2 == 0) ? "s" + h : "own" + d + "-" + k;
        add = (k % 3 == 0) ? "s" + ((h + 7) % SHARED) : "own" + d + "-" + (k + 1);
      }
      // Vendor-local names are the vendor's own (v7a3, own7-3): two vendors' same name with other IRIs is a
    // merge conflict, as the resolver has it.
    for (String p : List.of(pre, add)) {
        if (declared.add(p)) {
          String iri = p.startsWith("c") || p.equals("start") ? "chain:" + p : p.startsWith("s") ? "s:" + p : "v:" + p;
          ctx.append("    ").append(p).append(" - ").append(iri).append('\n');
          preds.append(" (").append(p).append(" ?x - item)");
        }
      }
      ctx.append("    v").append(d).append("a").append(k).append(" - v:a").append(k).append('\n');
      actions.append("  (:action v").append(d).append("a").append(k).append(" :parameters (?x - item) :precondition (").append(pre)
          .append(" ?x) :effect (and (").append(add).append(" ?x) (not (").append(pre).append(" ?x))))\n");
    }
    return "(define (domain vendor-" + d + ")\n  (:requirements :strips :typing :semantics)\n"
        + "  (:context\n" + ctx + "  )\n  (:types item)\n  (:predicates" + preds + ")\n" + actions + ")\n";
  }

  /** The problem over vendor 0's domain: (c0 x1) from (start x1), and the chain's own facts false. */
  static Path writeProblem(Path folder) throws IOException {
    Path p = folder.resolve("problem.pddls");
    Files.writeString(p, """
        (define (problem chain-x1)
          (:domain vendor-0)
          (:context
            s - http://example.org/shared#
            chain - http://example.org/chain#
            start - chain:start
            c0 - chain:c0
            x1 - s:x1)
          (:objects x1 - item)
          (:init (start x1))
          (:goal (c0 x1)))
        """);
    return p;
  }
}
