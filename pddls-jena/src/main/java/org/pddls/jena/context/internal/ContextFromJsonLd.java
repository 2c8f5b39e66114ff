package org.pddls.jena.context.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TermMapping;
import org.pddls.jena.context.ContextException;

/** JSON-LD {@code @context} to PDDLS {@code :context}: the inverse of {@link ContextToJsonLd}. */
public final class ContextFromJsonLd {

  private ContextFromJsonLd() {}

  public static Context translate(JsonValue v, String sourceName) {
    SourceSpan span = SourceSpan.at(sourceName, 0, 0);
    List<ContextEntry> entries = new ArrayList<>();
    List<Diagnostic> problems = new ArrayList<>();
    if (v instanceof JsonArray array) {
      for (JsonValue item : array) {
        if (item instanceof JsonArray) {
          problems.add(unsupported(span, "a nested array"));
        } else {
          addPart(item, span, entries, problems);
        }
      }
    } else {
      addPart(v, span, entries, problems);
    }
    if (!problems.isEmpty()) {
      throw new ContextException(problems);
    }
    return new Context(entries, span);
  }

  private static void addPart(
      JsonValue v, SourceSpan span, List<ContextEntry> entries, List<Diagnostic> problems) {
    if (v instanceof JsonString s) {
      entries.add(new ContextReference(iri(s.getString(), true, span), span));
    } else if (v instanceof JsonObject o) {
      for (Map.Entry<String, JsonValue> member : o.entrySet()) {
        String iri = definitionIri(member.getValue());
        if (iri == null) {
          problems.add(unsupported(span, "the definition of \"" + member.getKey() + "\""));
        } else {
          entries.add(new TermMapping(member.getKey(), iri(iri, false, span), span));
        }
      }
    } else {
      problems.add(unsupported(span, "a " + v.getValueType().name().toLowerCase() + " context"));
    }
  }

  /** The IRI of {@code "IRI"} or {@code {"@id": "IRI"[, "@prefix": bool]}}, else null. */
  private static String definitionIri(JsonValue v) {
    if (v instanceof JsonString s) {
      return s.getString();
    }
    if (v instanceof JsonObject o && o.get("@id") instanceof JsonString id) {
      for (Map.Entry<String, JsonValue> member : o.entrySet()) {
        boolean known =
            member.getKey().equals("@id")
                || (member.getKey().equals("@prefix")
                    && (member.getValue() == JsonValue.TRUE || member.getValue() == JsonValue.FALSE));
        if (!known) {
          return null;
        }
      }
      return id.getString();
    }
    return null;
  }

  private static IriRef iri(String text, boolean reference, SourceSpan span) {
    return new IriRef(text, IriForms.canonical(text, reference), span);
  }

  private static Diagnostic unsupported(SourceSpan span, String what) {
    return Diagnostic.error(
        span,
        "context-unsupported",
        "JSON-LD context feature not expressible in PDDLS: " + what,
        "a PDDLS :context holds term - IRI mappings and context references only");
  }
}
