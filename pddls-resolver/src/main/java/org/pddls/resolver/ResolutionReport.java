package org.pddls.resolver;

import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.pddls.core.model.Atom;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Term;
import org.pddls.jena.json.JsonWriter;
import org.pddls.jena.rdf.PddlVocabulary;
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
    JsonWriter w = JsonWriter.to(out, 2);
    new Json(w).report(resolution);
    w.finish();
  }

  /** The report through the JSON writer: fixed key order; the document and its lists one member a line. */
  private static final class Json {
    private final JsonWriter w;

    Json(JsonWriter w) {
      this.w = w;
    }

    void report(Resolution r) {
      w.beginObject();
      context();
      w.key("@type").value("Resolution");
      w.key("domain").value(r.domain().name());
      w.key("problem").value(r.problem().name());
      w.key("addedFacts").beginArray();
      r.addedFacts().forEach(this::fact);
      w.end();
      w.key("filledTypes").beginArray();
      r.filledTypes().forEach(this::filledType);
      w.end();
      w.key("unifications").beginArray();
      r.unifications().forEach(this::unification);
      w.end();
      w.key("importedObjects");
      strings(r.importedObjects());
      w.end();
    }

    /**
     * The {@code @context}: every term of the report, with how its values are read (IRIs as {@code @id},
     * sequences as {@code @list} so their order survives in RDF, names as plain strings).
     */
    private void context() {
      w.key("@context").beginObject();
      w.key("@version").value(1.1);
      term("pddl", PddlVocabulary.PDDL);
      term("pddls", PddlVocabulary.PDDLS);
      term("xsd", "http://www.w3.org/2001/XMLSchema#");
      for (String kind : List.of("Resolution", "AddedFact", "FilledType", "Unification", "Asserted", "Inferred",
          "Established")) {
        term(kind, "pddls:" + kind);
      }
      term("domain", "pddls:domainName");
      term("problem", "pddls:problemName");
      term("addedFacts", "pddls:addedFact", null, "@list");
      term("filledTypes", "pddls:filledType", null, "@list");
      term("unifications", "pddls:unification", null, "@list");
      term("importedObjects", "pddls:importedObject", null, "@list");
      term("fact", "pddls:fact");
      term("predicate", "pddls:predicate", "@id", null);
      term("arguments", "pddls:arguments", "@id", "@list");
      term("dynamic", "pddls:dynamic", "xsd:boolean", null);
      term("provenance", "pddls:provenance");
      term("assertedIn", "pddls:assertedIn", null, "@list");
      term("inferredBy", "pddls:inferredBy");
      term("establishedBy", "pddls:establishedBy");
      term("establishedFor", "pddls:establishedFor", "@id", null);
      term("round", "pddls:round", "xsd:integer", null);
      term("object", "pddls:objectName");
      term("objectIri", "pddls:objectIri", "@id", null);
      term("filledType", "pddls:typeName");
      term("typeIri", "pddls:typeIri", "@id", null);
      term("kind", "pddls:kind");
      term("unifiedAs", "pddls:unifiedAs");
      term("names", "pddls:unifiedName", null, "@list");
      term("iris", "pddls:unifiedIri", "@id", "@list");
      term("reason", "pddls:reason");
      w.end();
    }

    private void term(String term, String iri) {
      w.key(term).value(iri);
    }

    private void term(String term, String iri, String type, String container) {
      w.key(term).beginInlineObject().key("@id").value(iri);
      if (type != null) {
        w.key("@type").value(type);
      }
      if (container != null) {
        w.key("@container").value(container);
      }
      w.end();
    }

    private void fact(AddedFact f) {
      w.beginInlineObject();
      w.key("@type").value("AddedFact");
      w.key("fact").value(factText(f.atom()));
      w.key("predicate").value(f.predicateIri());
      w.key("arguments");
      strings(f.argumentIris());
      w.key("dynamic").value(f.dynamic());
      w.key("provenance");
      provenance(f.provenance());
      w.end();
    }

    private void filledType(FilledType t) {
      w.beginInlineObject();
      w.key("@type").value("FilledType");
      w.key("object").value(t.object());
      if (t.objectIri() != null) {
        w.key("objectIri").value(t.objectIri());
      }
      w.key("filledType").value(t.type());
      if (t.typeIri() != null) {
        w.key("typeIri").value(t.typeIri());
      }
      w.key("provenance");
      provenance(t.provenance());
      w.end();
    }

    private void unification(Unification u) {
      w.beginInlineObject();
      w.key("@type").value("Unification");
      w.key("kind").value(u.kind());
      w.key("unifiedAs").value(u.unifiedName());
      w.key("names");
      strings(u.names());
      w.key("iris");
      strings(u.iris());
      w.key("reason").value(u.reason());
      w.end();
    }

    private void provenance(Provenance p) {
      if (p == null) {
        w.nullValue();
        return;
      }
      w.beginInlineObject();
      if (p instanceof Provenance.Established e) {
        w.key("@type").value("Established");
        w.key("establishedBy").value(e.rule());
        w.key("establishedFor").value(e.predicate());
        w.key("round").value(e.round());
      } else if (p instanceof Provenance.Inferred i) {
        w.key("@type").value("Inferred");
        w.key("inferredBy").value(i.reasoner());
        w.key("round").value(i.round());
      } else {
        w.key("@type").value("Asserted");
        w.key("assertedIn");
        strings(((Provenance.Asserted) p).sources());
      }
      w.end();
    }

    private void strings(List<String> values) {
      w.beginInlineArray();
      values.forEach(w::value);
      w.end();
    }
  }
}
