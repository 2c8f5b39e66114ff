package org.pddls.resolver;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.pddls.core.model.Atom;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Term;
import org.pddls.reasoning.pipeline.Provenance;

/**
 * The report of a {@link Resolution} for people and machines: {@code resolution.jsonld} (every added fact
 * and filled type with its provenance and IRIs, and every unification, as JSON-LD 1.1 in the
 * {@code uri:pddls#} vocabulary of {@code ontologies/pddls.ttl}) and a short summary. Deterministic: the
 * output follows the resolution's own (stable) order and writes keys in a fixed order, so that two runs
 * over the same input give byte-identical files that diff well.
 */
public final class ResolutionReport {

  private final Resolution resolution;

  private ResolutionReport(Resolution resolution) {
    this.resolution = resolution;
  }

  public static ResolutionReport of(Resolution resolution) {
    return new ResolutionReport(resolution);
  }

  public Resolution resolution() {
    return resolution;
  }

  /** The atom as the output problem writes it, e.g. {@code (insertable CylindricalPillar_1 CylindricalHole_4)}. */
  public static String factText(Atom atom) {
    StringBuilder sb = new StringBuilder("(").append(atom.predicate());
    for (Term t : atom.arguments()) {
      sb.append(' ').append(termText(t));
    }
    return sb.append(')').toString();
  }

  private static String termText(Term t) {
    if (t instanceof ObjectName o) {
      return o.name();
    }
    if (t instanceof FunctionTerm f) {
      StringBuilder sb = new StringBuilder("(").append(f.function());
      f.arguments().forEach(a -> sb.append(' ').append(termText(a)));
      return sb.append(')').toString();
    }
    return t.toString();
  }

  /**
   * Where a fact came from, in one line: {@code added by rule R}, {@code inferred by OWL (HermiT)} or
   * {@code asserted in FILE}; the comment above the fact's group in the output problem.
   */
  public static String origin(Provenance p) {
    if (p instanceof Provenance.Established e) {
      return "added by rule " + e.rule();
    }
    if (p instanceof Provenance.Inferred i) {
      return "inferred by " + i.reasoner();
    }
    return "asserted in " + String.join(", ", ((Provenance.Asserted) p).sources());
  }

  // --- summary ----------------------------------------------------------------------------------------

  /**
   * A few lines for the terminal: facts added by OWL and by each rule (static and dynamic), types filled,
   * names unified, objects imported.
   */
  public List<String> summary() {
    Map<String, int[]> byOrigin = new LinkedHashMap<>();
    for (AddedFact f : resolution.addedFacts()) {
      int[] counts = byOrigin.computeIfAbsent(origin(f.provenance()), k -> new int[2]);
      counts[f.dynamic() ? 1 : 0]++;
    }
    List<String> lines = new ArrayList<>();
    lines.add(count(resolution.addedFacts().size(), "fact") + " added");
    byOrigin.forEach((origin, c) -> lines.add(String.format(Locale.ROOT, "  %d %s (%d static, %d dynamic)",
        c[0] + c[1], origin, c[0], c[1])));
    lines.add(count(resolution.filledTypes().size(), "type") + " filled");
    resolution.filledTypes().forEach(t -> lines.add("  " + t.object() + " - " + t.type()));
    lines.add(count(resolution.unifications().size(), "unification") + "");
    resolution.unifications().forEach(u ->
        lines.add("  " + u.kind() + " " + String.join(", ", u.names()) + " -> " + u.unifiedName()
            + " (" + u.reason() + ")"));
    if (!resolution.importedObjects().isEmpty()) {
      lines.add(count(resolution.importedObjects().size(), "object") + " imported: "
          + String.join(" ", resolution.importedObjects()));
    }
    return lines;
  }

  private static String count(int n, String noun) {
    return n + " " + noun + (n == 1 ? "" : "s");
  }

  // --- JSON-LD ----------------------------------------------------------------------------------------

  /** {@code resolution.jsonld}, ending with a newline. */
  public String jsonLd() {
    StringBuilder sb = new StringBuilder();
    writeJsonLd(sb);
    return sb.toString();
  }

  /**
   * Writes {@code resolution.jsonld} to {@code out}, streaming fact by fact.
   *
   * @throws UncheckedIOException when {@code out} fails
   */
  public void writeJsonLd(Appendable out) {
    try {
      new Json(out).report(resolution);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** A hand-written JSON emitter: fixed key order and layout, nothing buffered beyond a 64 KB chunk. */
  private static final class Json {

    /**
     * The {@code @context}: every term of the report, with how its values are read (IRIs as {@code @id},
     * sequences as {@code @list} so their order survives in RDF, names as plain strings).
     */
    private static final String CONTEXT = """
          "@context": {
            "@version": 1.1,
            "pddl": "uri:pddl#",
            "pddls": "uri:pddls#",
            "xsd": "http://www.w3.org/2001/XMLSchema#",
            "Resolution": "pddls:Resolution",
            "AddedFact": "pddls:AddedFact",
            "FilledType": "pddls:FilledType",
            "Unification": "pddls:Unification",
            "Asserted": "pddls:Asserted",
            "Inferred": "pddls:Inferred",
            "Established": "pddls:Established",
            "domain": "pddls:domainName",
            "problem": "pddls:problemName",
            "addedFacts": {"@id": "pddls:addedFact", "@container": "@list"},
            "filledTypes": {"@id": "pddls:filledType", "@container": "@list"},
            "unifications": {"@id": "pddls:unification", "@container": "@list"},
            "importedObjects": {"@id": "pddls:importedObject", "@container": "@list"},
            "fact": "pddls:fact",
            "predicate": {"@id": "pddls:predicate", "@type": "@id"},
            "arguments": {"@id": "pddls:arguments", "@type": "@id", "@container": "@list"},
            "dynamic": {"@id": "pddls:dynamic", "@type": "xsd:boolean"},
            "provenance": "pddls:provenance",
            "assertedIn": {"@id": "pddls:assertedIn", "@container": "@list"},
            "inferredBy": "pddls:inferredBy",
            "establishedBy": "pddls:establishedBy",
            "establishedFor": {"@id": "pddls:establishedFor", "@type": "@id"},
            "round": {"@id": "pddls:round", "@type": "xsd:integer"},
            "object": "pddls:objectName",
            "objectIri": {"@id": "pddls:objectIri", "@type": "@id"},
            "filledType": "pddls:typeName",
            "typeIri": {"@id": "pddls:typeIri", "@type": "@id"},
            "kind": "pddls:kind",
            "unifiedAs": "pddls:unifiedAs",
            "names": {"@id": "pddls:unifiedName", "@container": "@list"},
            "iris": {"@id": "pddls:unifiedIri", "@type": "@id", "@container": "@list"},
            "reason": "pddls:reason"
          },
        """;

    // Lines go to a buffer handed to out in chunks: out is usually a Writer whose every append passes its
    // charset encoder and lock (177,665 facts, 64 MB at the scaled pegs and holes, N = 1000).
    private static final int CHUNK = 1 << 16;

    private final Appendable out;
    private final StringBuilder buffer = new StringBuilder(CHUNK + 1024);
    // Facts of one rule share one provenance object: its text is made once.
    private final Map<Provenance, String> provenanceText = new IdentityHashMap<>();

    Json(Appendable out) {
      this.out = out;
    }

    void report(Resolution r) throws IOException {
      buffer.append("{\n").append(CONTEXT);
      buffer.append("  \"@type\": \"Resolution\",\n");
      buffer.append("  \"domain\": ").append(string(r.domain().name())).append(",\n");
      buffer.append("  \"problem\": ").append(string(r.problem().name())).append(",\n");
      buffer.append("  \"addedFacts\": [");
      for (int i = 0; i < r.addedFacts().size(); i++) {
        buffer.append(i == 0 ? "\n    " : ",\n    ");
        fact(r.addedFacts().get(i));
        flushIfFull();
      }
      buffer.append(r.addedFacts().isEmpty() ? "],\n" : "\n  ],\n");
      buffer.append("  \"filledTypes\": [");
      for (int i = 0; i < r.filledTypes().size(); i++) {
        buffer.append(i == 0 ? "\n    " : ",\n    ").append(filledType(r.filledTypes().get(i)));
        flushIfFull();
      }
      buffer.append(r.filledTypes().isEmpty() ? "],\n" : "\n  ],\n");
      buffer.append("  \"unifications\": [");
      for (int i = 0; i < r.unifications().size(); i++) {
        buffer.append(i == 0 ? "\n    " : ",\n    ").append(unification(r.unifications().get(i)));
        flushIfFull();
      }
      buffer.append(r.unifications().isEmpty() ? "],\n" : "\n  ],\n");
      buffer.append("  \"importedObjects\": ").append(strings(r.importedObjects())).append("\n}\n");
      out.append(buffer);
      buffer.setLength(0);
    }

    private void flushIfFull() throws IOException {
      if (buffer.length() >= CHUNK) {
        out.append(buffer);
        buffer.setLength(0);
      }
    }

    private void fact(AddedFact f) {
      buffer.append("{\"@type\": \"AddedFact\", \"fact\": ");
      string(buffer, factText(f.atom()));
      buffer.append(", \"predicate\": ");
      string(buffer, f.predicateIri());
      buffer.append(", \"arguments\": [");
      List<String> iris = f.argumentIris();
      for (int i = 0; i < iris.size(); i++) {
        if (i > 0) {
          buffer.append(", ");
        }
        string(buffer, iris.get(i));
      }
      buffer.append("], \"dynamic\": ").append(f.dynamic()).append(", \"provenance\": ")
          .append(provenanceText.computeIfAbsent(f.provenance(), Json::provenance)).append('}');
    }

    private String filledType(FilledType t) {
      return "{\"@type\": \"FilledType\", \"object\": " + string(t.object())
          + optional("objectIri", t.objectIri())
          + ", \"filledType\": " + string(t.type())
          + optional("typeIri", t.typeIri())
          + ", \"provenance\": " + provenance(t.provenance()) + "}";
    }

    private static String unification(Unification u) {
      return "{\"@type\": \"Unification\", \"kind\": " + string(u.kind())
          + ", \"unifiedAs\": " + string(u.unifiedName())
          + ", \"names\": " + strings(u.names())
          + ", \"iris\": " + strings(u.iris())
          + ", \"reason\": " + string(u.reason()) + "}";
    }

    private static String provenance(Provenance p) {
      if (p == null) {
        return "null";
      }
      if (p instanceof Provenance.Established e) {
        return "{\"@type\": \"Established\", \"establishedBy\": " + string(e.rule())
            + ", \"establishedFor\": " + string(e.predicate()) + ", \"round\": " + e.round() + "}";
      }
      if (p instanceof Provenance.Inferred i) {
        return "{\"@type\": \"Inferred\", \"inferredBy\": " + string(i.reasoner())
            + ", \"round\": " + i.round() + "}";
      }
      return "{\"@type\": \"Asserted\", \"assertedIn\": "
          + strings(((Provenance.Asserted) p).sources()) + "}";
    }

    private static String optional(String key, String value) {
      return value == null ? "" : ", \"" + key + "\": " + string(value);
    }

    private static String strings(List<String> values) {
      StringBuilder sb = new StringBuilder("[");
      for (int i = 0; i < values.size(); i++) {
        sb.append(i == 0 ? "" : ", ").append(string(values.get(i)));
      }
      return sb.append(']').toString();
    }

    /** A JSON string literal (RFC 8259 escapes; non-ASCII is written as is, the file is UTF-8); null as null. */
    private static String string(String s) {
      if (s == null) {
        return "null";
      }
      StringBuilder sb = new StringBuilder(s.length() + 2);
      string(sb, s);
      return sb.toString();
    }

    private static void string(StringBuilder sb, String s) {
      if (s == null) {
        sb.append("null");
        return;
      }
      sb.append('"');
      for (int i = 0; i < s.length(); i++) {
        char c = s.charAt(i);
        switch (c) {
          case '"' -> sb.append("\\\"");
          case '\\' -> sb.append("\\\\");
          case '\n' -> sb.append("\\n");
          case '\r' -> sb.append("\\r");
          case '\t' -> sb.append("\\t");
          default -> {
            if (c < 0x20) {
              sb.append(String.format(Locale.ROOT, "\\u%04x", (int) c));
            } else {
              sb.append(c);
            }
          }
        }
      }
      sb.append('"');
    }
  }
}
