package org.pddls.repository;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** Vendor domains written as files: {@code count} domains of {@code skills} actions over shared predicates. */
final class GeneratedDomains {

  private GeneratedDomains() {}

  static List<Path> write(Path folder, int count, int skills) throws IOException {
    Files.createDirectories(folder);
    List<Path> out = new ArrayList<>();
    for (int d = 0; d < count; d++) {
      StringBuilder sb = new StringBuilder();
      sb.append("(define (domain vendor-").append(d).append(")\n  (:requirements :strips :typing :semantics)\n")
          .append("  (:context\n    v - http://vendor-").append(d).append(".example/skills#\n")
          .append("    s - http://example.org/shared#\n    item - s:Item\n");
      for (int k = 0; k < skills; k++) {
        sb.append("    p").append(k).append(" - s:p").append((d + k) % 50).append("\n");
        sb.append("    a").append(k).append(" - v:a").append(k).append("\n");
      }
      sb.append("  )\n  (:types item)\n  (:predicates");
      for (int k = 0; k < skills; k++) {
        sb.append(" (p").append(k).append(" ?x - item)");
      }
      sb.append(")\n");
      for (int k = 0; k < skills; k++) {
        sb.append("  (:action a").append(k).append(" :parameters (?x - item) :precondition (p").append(k)
            .append(" ?x) :effect (and (p").append((k + 1) % skills).append(" ?x) (not (p").append(k).append(" ?x))))\n");
      }
      sb.append(")\n");
      Path f = folder.resolve("vendor-" + d + ".pddls");
      Files.writeString(f, sb.toString());
      out.add(f);
    }
    return out;
  }
}
