package org.pddls.reasoning.kb.internal;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.util.function.Predicate;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.irix.IRIxResolver;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParserRegistry;
import org.apache.jena.riot.RIOT;
import org.apache.jena.riot.system.ErrorHandler;
import org.apache.jena.riot.system.ParserProfileStd;
import org.apache.jena.riot.system.PrefixMapFactory;
import org.apache.jena.riot.system.RiotLib;
import org.apache.jena.riot.system.StreamRDFLib;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.StageClock;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.KnowledgeSource;

/**
 * Where a triple is written in a document of the knowledge, for a diagnostic about it (a rule that is
 * refused, an axiom of an inconsistency): the document is read again with a parser that knows positions,
 * up to the first triple wanted. The knowledge base keeps triples, not positions, since only an error needs
 * them. Turtle and N-Triples give the line and column of the triple's object; another syntax, a document
 * not read from a local file or larger than {@link #MAX_BYTES}, a triple not found, or the call's deadline
 * passing first gives the document alone.
 */
public final class TriplePositions {

  /**
   * The largest document read again for a position: a diagnostic about a rule in a larger one names the
   * document only, rather than parse it twice on every call that reports it.
   */
  static final long MAX_BYTES = 16L << 20;

  private TriplePositions() {}

  /** The first triple {@code wanted} in {@code source}: its object's line and column, else the document. */
  public static SourceSpan locate(KnowledgeSource source, Predicate<Triple> wanted) {
    Found found = find(source, wanted);
    if (found == null) {
      return SourceSpan.at(source.name(), 0, 0);
    }
    int[] at = LineEndPositions.remap(found.content, found.line, found.column);
    return SourceSpan.at(source.name(), at[0], at[1]);
  }

  /**
   * A position in the text of the literal object of the first triple {@code wanted} (line and column from 1,
   * lines ending at LF, as a SPARQL parser counts them) as a position in the document: followed through the
   * document's characters from the literal's opening quotes, so only where the document writes those
   * characters as they are (no escape before the position); else the literal's own place.
   */
  public static SourceSpan insideLiteral(KnowledgeSource source, Predicate<Triple> wanted, int line, int column) {
    Found found = find(source, wanted);
    if (found == null) {
      return SourceSpan.at(source.name(), 0, 0);
    }
    int[] at = LiteralText.follow(found.content, found.line, found.column, found.object, line, column);
    if (at == null) {
      at = new int[] {found.line, found.column};
    }
    at = LineEndPositions.remap(found.content, at[0], at[1]);
    return SourceSpan.at(source.name(), at[0], at[1]);
  }

  private static Found find(KnowledgeSource source, Predicate<Triple> wanted) {
    Lang lang = source.format() == KnowledgeFormat.TURTLE ? Lang.TURTLE
        : source.format() == KnowledgeFormat.N_TRIPLES ? Lang.NTRIPLES : null;
    if (lang == null || source.file() == null || CallDeadline.current().expired()) {
      return null;
    }
    byte[] content;
    try {
      if (Files.size(source.file()) > MAX_BYTES) {
        return null;
      }
      content = Files.readAllBytes(source.file());
    } catch (IOException | RuntimeException e) {
      return null;
    }
    Finder finder = new Finder(source.file().toAbsolutePath().toUri().toString(), wanted, content);
    try {
      RDFParserRegistry.getFactory(lang).create(lang, finder)
          .read(new ByteArrayInputStream(content), finder.getBaseURI(), null, StreamRDFLib.sinkNull(), RIOT.getContext());
    } catch (Found found) {
      return found;
    } catch (StageClock.DeadlinePassedException e) {
      // the call's deadline came first: the document's name is the place, the diagnostic is not lost
    } catch (RuntimeException | StackOverflowError e) {
      // the document no longer reads as it did: its name is what is known
    }
    return null;
  }

  /** The standard profile, stopping the parse at the first triple wanted. */
  private static final class Finder extends ParserProfileStd {
    private final Predicate<Triple> wanted;
    private final byte[] content;
    private final StageClock clock = StageClock.of("finding a diagnostic's place", SourceSpan.NONE);

    Finder(String base, Predicate<Triple> wanted, byte[] content) {
      super(RiotLib.factoryRDF(), QUIET, IRIxResolver.create(base).allowRelative(true).build(),
          PrefixMapFactory.create(), RIOT.getContext().copy(), false, false);
      this.wanted = wanted;
      this.content = content;
    }

    // The parsers pass the position of the last token read, the triple's object.
    @Override
    public Triple createTriple(Node s, Node p, Node o, long line, long col) {
      clock.tick();
      Triple t = super.createTriple(s, p, o, line, col);
      if (wanted.test(t)) {
        throw new Found(content, (int) line, (int) col, o);
      }
      return t;
    }
  }

  private static final ErrorHandler QUIET = new ErrorHandler() {
    @Override
    public void warning(String message, long line, long col) {}

    @Override
    public void error(String message, long line, long col) {}

    @Override
    public void fatal(String message, long line, long col) {
      throw new IllegalStateException(message);
    }
  };

  /** Ends the parse at the triple found: the document, where its object is written, the object. */
  private static final class Found extends RuntimeException {
    final transient byte[] content;
    final int line;
    final int column;
    final transient Node object;

    Found(byte[] content, int line, int column, Node object) {
      super(null, null, false, false);
      this.content = content;
      this.line = line;
      this.column = column;
      this.object = object;
    }
  }
}
