package org.pddls.core.io;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.SyntaxException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;

/** The one check of every reader that wants a domain or a problem, in whatever format it was read. */
public final class DocumentKinds {

  private DocumentKinds() {}

  /**
   * {@code document} as the kind asked for, or an error {@code wrong-kind} at its {@code define}.
   *
   * @param hint what the user should do instead, e.g. which option takes the other kind
   * @throws SyntaxException when {@code document} is of the other kind
   */
  public static <T extends PddlDocument> T expect(Class<T> kind, PddlDocument document, String hint) {
    if (kind.isInstance(document)) {
      return kind.cast(document);
    }
    throw new SyntaxException(List.of(Diagnostic.error(document.span(), "wrong-kind",
        "expected a " + kindName(kind) + ", found " + kindName(document.getClass()) + " '" + document.name() + "'",
        hint)));
  }

  /** {@code domain} or {@code problem}. */
  public static String kindName(Class<?> kind) {
    return Domain.class.isAssignableFrom(kind) ? "domain" : "problem";
  }
}
