package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.Token;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.TermMapping;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsLexer;

/** The PDDLS {@code (:context ...)}: term mappings and context references, in the order written. */
final class ContextBuilder {

  private final Builders b;

  ContextBuilder(Builders b) {
    this.b = b;
  }

  Context context(PddlsGrammar.ContextDefContext ctx) {
    List<ContextEntry> entries = new ArrayList<>();
    for (PddlsGrammar.ContextEntryContext entry : ctx.contextEntry()) {
      if (entry instanceof PddlsGrammar.TermMappingContext m) {
        entries.add(new TermMapping(m.contextTerm().getStart().getText(), iri(m.iri()), b.span(m)));
      } else if (entry instanceof PddlsGrammar.ContextReferenceContext r) {
        entries.add(new ContextReference(iri(r.iri()), b.span(r)));
      }
    }
    return new Context(entries, b.span(ctx));
  }

  /** The text without its brackets or quotes; escapes in quoted file names are kept as written. */
  private IriRef iri(PddlsGrammar.IriContext ctx) {
    Token t = ctx.getStart();
    String text = t.getText();
    return switch (t.getType()) {
      case PddlsLexer.ANGLE_IRI ->
          new IriRef(text.substring(1, text.length() - 1), IriRef.Form.ANGLE, b.span(t));
      case PddlsLexer.QUOTED ->
          new IriRef(text.substring(1, text.length() - 1), IriRef.Form.QUOTED, b.span(t));
      default -> new IriRef(text, IriRef.Form.BARE, b.span(t));
    };
  }
}
