package org.pddls.bench.resolve;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.apache.jena.graph.Node;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.pddls.bench.generate.PegsAndHolesGenerator;

/**
 * Writes the scaled pegs-and-holes inputs of size N as files: the knowledge ({@link PegsAndHolesGenerator}
 * with IBM's SPARQL rule, as N-Triples) and a PDDLS problem listing every pillar and hole, bound to its
 * IRI, all {@code available}; the domain is the paper's (scenario pegs-and-holes). The expected facts come
 * from {@link InsertablePairs} over the written file, and must agree with the generator's own count.
 */
public final class ScaledPegsAndHoles {

  private ScaledPegsAndHoles() {}

  public static ResolveCase write(int n, long seed, Path domain, Path dir) throws IOException {
    PegsAndHolesGenerator g = new PegsAndHolesGenerator(n, seed);
    Files.createDirectories(dir);
    Path kb = dir.resolve("scaled-" + n + ".nt");
    try (OutputStream out = Files.newOutputStream(kb)) {
      RDFDataMgr.write(out, g.knowledge(PegsAndHolesGenerator.Rule.SPARQL), Lang.NTRIPLES);
    }
    Path problem = Files.writeString(dir.resolve("scaled-" + n + ".pddls"), problemText(g));
    Set<List<String>> expected = new HashSet<>();
    java.util.Map<String, String> names = new java.util.HashMap<>();
    for (List<String> pair : InsertablePairs.of(kb)) {
      expected.add(List.of("insertable", names.computeIfAbsent(pair.get(0), ScaledPegsAndHoles::localName),
          names.computeIfAbsent(pair.get(1), ScaledPegsAndHoles::localName)));
    }
    if (expected.size() != g.expectedInsertable()) {
      throw new IllegalStateException("the two independent counts disagree for N=" + n + ": "
          + expected.size() + " pairs from the knowledge file, " + g.expectedInsertable() + " from the generator");
    }
    return new ResolveCase("scaled N=" + n, n, List.of(domain), problem, List.of(kb), expected,
        "IBM's rule evaluated in plain Java over " + kb.getFileName() + " (= generator's count)");
  }

  private static String problemText(PegsAndHolesGenerator g) {
    StringBuilder context = new StringBuilder();
    StringBuilder objects = new StringBuilder();
    StringBuilder init = new StringBuilder();
    List<Node> pillars = g.pillars();
    for (List<Node> items : List.of(pillars, g.holes())) {
      // Compared by identity on purpose: the generator may return a fresh list per call.
      String type = items == pillars ? "pillar" : "hole";
      for (Node o : items) {
        String name = localName(o.getURI());
        context.append("\n    ").append(name).append(" - ").append(o.getURI());
        objects.append("\n    ").append(name).append(" - ").append(type);
        init.append("\n    (available ").append(name).append(')');
      }
    }
    return "(define (problem scaled)\n  (:domain example-ur5-domain)\n  (:context\n"
        + "    available - uri:cril/action/available" + context + ")\n  (:objects" + objects + ")\n  (:init"
        + init + ")\n  (:goal (not (available Hole_1))))\n";
  }

  private static String localName(String iri) {
    return iri.substring(iri.lastIndexOf('/') + 1);
  }
}
