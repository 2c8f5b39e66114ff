package org.pddls.bench.cold;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.apache.jena.graph.Node;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.pddls.bench.generate.PegsAndHolesGenerator;

/**
 * IBM's demo2 scaled to N pillars and N holes, in demo2's own form so that IBM's {@code pddlsc} reads it too:
 * demo2's domain, a problem like demo2's (every pillar {@code available}, every hole {@code clear}, the two
 * counters) and the knowledge of {@link PegsAndHolesGenerator} (IBM's T-box and SPARQL rule, the objects'
 * shapes and sizes) as N-Triples.
 */
final class DemoScaledInputs {

  private DemoScaledInputs() {}

  static ColdCase write(int n, long seed, Path demoDomain, Path dir) throws IOException {
    PegsAndHolesGenerator g = new PegsAndHolesGenerator(n, seed);
    Files.createDirectories(dir);
    Path kb = dir.resolve("demo2-scaled-" + n + ".nt");
    try (OutputStream out = Files.newOutputStream(kb)) {
      RDFDataMgr.write(out, g.knowledge(PegsAndHolesGenerator.Rule.SPARQL), Lang.NTRIPLES);
    }
    StringBuilder context = new StringBuilder();
    StringBuilder objects = new StringBuilder();
    StringBuilder init = new StringBuilder();
    appendItems(g.pillars(), "pillar", "available", context, objects, init);
    appendItems(g.holes(), "hole", "clear", context, objects, init);
    String problem = "(define (problem demo2-scaled-" + n + ")\n  (:domain planners-demo2)\n  (:context\n"
        + "    available - uri:cril/action/available\n    clear - uri:cril/action/clear" + context + ")\n"
        + "  (:objects" + objects + ")\n  (:init" + init + "\n    (= (number-of-pillars-inserted) 0)\n"
        + "    (= (number-of-pillars-to-insert) " + n + "))\n"
        + "  (:goal (and (= (number-of-pillars-inserted) (number-of-pillars-to-insert)))))\n";
    Path p = Files.writeString(dir.resolve("demo2-scaled-" + n + ".pddls"), problem);
    return new ColdCase("demo2 scaled N=" + n, demoDomain, p, List.of(kb), true);
  }

  private static void appendItems(List<Node> items, String type, String fact, StringBuilder context,
      StringBuilder objects, StringBuilder init) {
    for (Node o : items) {
      String iri = o.getURI();
      String name = iri.substring(iri.lastIndexOf('/') + 1);
      context.append("\n    ").append(name).append(" - ").append(iri);
      objects.append("\n    ").append(name).append(" - ").append(type);
      init.append("\n    (").append(fact).append(' ').append(name).append(')');
    }
  }
}
