package org.pddls.jena.context.internal;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.TermMapping;

/** How an IRI is written in PDDLS when only its text is known (it came from JSON). */
public final class IriForms {

  private IriForms() {}

  public static IriRef.Form canonical(String text, boolean reference) {
    return IriRef.canonicalForm(text, reference);
  }

  public static Context canonicalize(Context c) {
    if (c == null) {
      return null;
    }
    List<ContextEntry> out = new ArrayList<>(c.entries().size());
    for (ContextEntry e : c.entries()) {
      if (e instanceof TermMapping m) {
        out.add(new TermMapping(m.term(), recast(m.iri(), false), m.span()));
      } else if (e instanceof ContextReference r) {
        out.add(new ContextReference(recast(r.document(), true), r.span()));
      }
    }
    return new Context(out, c.span());
  }

  private static IriRef recast(IriRef iri, boolean reference) {
    return new IriRef(iri.text(), canonical(iri.text(), reference), iri.span());
  }
}
