package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.CharStream;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.StageClock;
import org.pddls.core.model.Domain;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TypedName;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsLexer;

/**
 * The parse of well-formed input in time and memory linear in its size: tokens are read from the lexer one
 * at a time (never a token list of the whole file), the document is cut into its top-level sections, each
 * parsed on its own and turned into its piece of the model before the next is read, and {@code :init} is
 * cut further into its elements, so no parse tree larger than one section (or one init element) ever
 * exists. Plain init atoms and values ({@code (= (f a) 3)}) and plain typed lists are built straight from
 * their tokens.
 *
 * <p>It handles the well-formed case only. At the first sign of trouble — a lexical-error token, nesting
 * deeper than the limit, unbalanced parentheses, a chunk that does not parse — it gives up and returns
 * null; {@link ParserEngine} then runs the classic whole-file parse, which reports every error exactly as it
 * always did. So that giving up leaves no trace, the model builders' diagnostics (warnings, semantic
 * errors) are held here and passed on only when the streaming parse succeeds, in the order the classic
 * parse would report them.
 */
final class StreamingParse {

  /** Control flow: the classic parse must take over. No stack trace, one instance. */
  static final class GiveUp extends RuntimeException {
    static final GiveUp INSTANCE = new GiveUp();

    private GiveUp() {
      super(null, null, false, false);
    }
  }

  private final PddlsLexer lexer;
  private final Spans spans;
  private final int maxDepth;
  private final DiagnosticBuffer diagnostics = new DiagnosticBuffer();
  private final Builders b;
  private final DocumentBuilder documents;
  private final ChunkParser chunks;
  /** Every token is a step: a file of any size is read only until the call's deadline. */
  private final StageClock clock;
  /** The last token read: where a parse stopped by the deadline had got to. */
  private Token last;
  /** Parentheses open, counted as the pre-scan ({@link TokenScan}) counts them. */
  private int depth;

  /**
   * @param source see {@link Builders#Builders}
   */
  StreamingParse(CharStream chars, String source, Spans spans, ParserSettings settings) {
    this.lexer = new PddlsLexer(chars);
    lexer.removeErrorListeners();
    this.spans = spans;
    this.maxDepth = settings.maxNestingDepth();
    this.b = new Builders(spans, diagnostics, settings, source);
    this.documents = new DocumentBuilder(b);
    this.chunks = new ChunkParser(lexer);
    String file = spans.file() == null ? "" : spans.file();
    this.clock = StageClock.of("parsing " + (file.isEmpty() ? "the input" : file), SourceSpan.at(file, 0, 0));
  }

  /** The document, or null when the classic parse must run; then nothing has been reported. */
  PddlDocument parse() {
    try {
      return document();
    } catch (StageClock.DeadlinePassedException e) {
      // Not the input's fault: the classic parse would only take longer. Placed where the parse had got to.
      throw last == null ? e : e.at(spans.of(last));
    } catch (RuntimeException | StackOverflowError e) {
      return null; // GiveUp, or anything unexpected: the classic parse knows how to report it
    }
  }

  /** After a successful {@link #parse}: the builders' diagnostics, in order. */
  void replayDiagnostics(ErrorHandler handler) {
    diagnostics.replayTo(handler);
  }

  // ---------------------------------------------------------------- document structure

  /** {@code (define (domain|problem NAME) section* )} then the end of input. */
  private PddlDocument document() {
    Token define = expect(PddlsLexer.LP);
    expect(PddlsLexer.DEFINE);
    expect(PddlsLexer.LP);
    Token kind = next();
    Token name = next();
    if (!TokenSets.isName(name.getType())) {
      throw GiveUp.INSTANCE;
    }
    expect(PddlsLexer.RP);
    return switch (kind.getType()) {
      case PddlsLexer.DOMAIN -> domain(define, name);
      case PddlsLexer.PROBLEM -> problem(define, name);
      default -> throw GiveUp.INSTANCE;
    };
  }

  private Domain domain(Token define, Token name) {
    Domain.Builder domain = Domain.builder(b.name(name));
    SectionTracker sections = documents.domainSections();
    Token t;
    for (t = next(); t.getType() != PddlsLexer.RP; t = next()) {
      List<Token> tokens = section(t);
      int keyword = tokens.get(1).getType();
      if ((keyword == PddlsLexer.K_TYPES || keyword == PddlsLexer.K_CONSTANTS) && isPlainTypedList(tokens)) {
        List<TypedName> names = plainTypedList(sections, tokens);
        if (names != null && keyword == PddlsLexer.K_TYPES) {
          domain.types(names);
        } else if (names != null) {
          domain.constants(names);
        }
      } else {
        documents.domainSection(domain, sections, child(chunks.parse(tokens, PddlsGrammar::domainSection)));
      }
    }
    end();
    return domain.span(spans.between(define, t)).build();
  }

  private Problem problem(Token define, Token name) {
    Problem.Builder problem = Problem.builder(b.name(name), "");
    SectionTracker sections = documents.problemSections();
    Token t;
    for (t = next(); t.getType() != PddlsLexer.RP; t = next()) {
      if (t.getType() != PddlsLexer.LP) {
        throw GiveUp.INSTANCE;
      }
      open();
      Token keyword = next();
      if (keyword.getType() == PddlsLexer.K_INIT) {
        init(problem, sections, t, keyword);
        continue;
      }
      List<Token> tokens = new ArrayList<>();
      tokens.add(t);
      tokens.add(keyword);
      if (keyword.getType() == PddlsLexer.LP) {
        open();
      } else if (keyword.getType() == PddlsLexer.RP) {
        throw GiveUp.INSTANCE;
      }
      rest(tokens, depth - (keyword.getType() == PddlsLexer.LP ? 2 : 1));
      if (keyword.getType() == PddlsLexer.K_OBJECTS && isPlainTypedList(tokens)) {
        List<TypedName> names = plainTypedList(sections, tokens);
        if (names != null) {
          problem.objects(names);
        }
      } else {
        documents.problemSection(problem, sections, child(chunks.parse(tokens, PddlsGrammar::problemSection)));
      }
    }
    end();
    SourceSpan span = spans.between(define, t);
    problem.span(span);
    documents.requireDomain(sections, name, span);
    return problem.build();
  }

  /**
   * {@code (:init element*)}, one element at a time: a plain atom straight from its tokens, anything else
   * through the grammar's {@code initElement} rule. The section's span (for duplicate and order checks) is
   * known only at its end, so its check runs then and its diagnostics are moved before the elements'.
   */
  private void init(Problem.Builder problem, SectionTracker sections, Token open, Token keyword) {
    int mark = diagnostics.size();
    List<InitElement> elements = new ArrayList<>();
    List<Token> element = new ArrayList<>();
    Token t;
    for (t = next(); t.getType() != PddlsLexer.RP; t = next()) {
      if (t.getType() != PddlsLexer.LP) {
        throw GiveUp.INSTANCE;
      }
      open();
      element.clear();
      element.add(t);
      rest(element, depth - 1);
      InitElement plain = b.init.plainAtom(element);
      if (plain == null) {
        plain = b.init.plainAssignment(element);
      }
      elements.add(plain != null ? plain : chunks.parse(element, PddlsGrammar::initElement).accept(b.init));
    }
    depth--;
    int before = diagnostics.size();
    boolean entered = sections.enter(keyword.getText(), spans.between(open, t), false);
    int entering = diagnostics.size() - before;
    diagnostics.moveTail(before, mark);
    if (entered) {
      problem.init(elements);
    } else {
      diagnostics.drop(mark + entering, diagnostics.size()); // the classic parse skips a duplicate section
    }
  }

  private static boolean isPlainTypedList(List<Token> tokens) {
    return TypedListBuilder.isPlain(tokens, 2, tokens.size() - 1);
  }

  /** The names of a plain typed-list section, or null for a duplicate section (which is skipped). */
  private List<TypedName> plainTypedList(SectionTracker sections, List<Token> tokens) {
    if (!sections.enter(tokens.get(1).getText(), spans.between(tokens.get(0), tokens.get(tokens.size() - 1)), false)) {
      return null;
    }
    return b.typedLists.plainNames(tokens, 2, tokens.size() - 1);
  }

  /** The definition inside a {@code domainSection}/{@code problemSection} context. */
  private static ParserRuleContext child(ParserRuleContext section) {
    return (ParserRuleContext) section.getChild(0);
  }

  // ---------------------------------------------------------------- tokens

  /** The tokens of one section, from its '(' to the matching ')'. */
  private List<Token> section(Token first) {
    if (first.getType() != PddlsLexer.LP) {
      throw GiveUp.INSTANCE;
    }
    open();
    List<Token> tokens = new ArrayList<>();
    tokens.add(first);
    return rest(tokens, depth - 1);
  }

  /** Adds tokens up to and including the ')' that brings the depth back to {@code base}. */
  private List<Token> rest(List<Token> tokens, int base) {
    while (depth > base) {
      Token t = next();
      tokens.add(t);
      switch (t.getType()) {
        case PddlsLexer.LP -> open();
        case PddlsLexer.RP -> depth--;
        case Token.EOF -> throw GiveUp.INSTANCE;
        default -> {
          // a token inside the chunk
        }
      }
    }
    return tokens;
  }

  /** The ')' of the define: nothing may follow it. */
  private void end() {
    depth--;
    if (next().getType() != Token.EOF) {
      throw GiveUp.INSTANCE;
    }
  }

  private Token expect(int type) {
    Token t = next();
    if (t.getType() != type) {
      throw GiveUp.INSTANCE;
    }
    if (type == PddlsLexer.LP) {
      open();
    } else if (type == PddlsLexer.RP) {
      depth--;
    }
    return t;
  }

  /** The same limit as the pre-scan: refuse a '(' when {@code maxDepth} are open already. */
  private void open() {
    if (depth >= maxDepth) {
      throw GiveUp.INSTANCE;
    }
    depth++;
  }

  /** The next token; one on the error channel means a lexical error, which the classic parse reports. */
  private Token next() {
    clock.tick();
    Token t = lexer.nextToken();
    last = t;
    if (t.getChannel() != Token.DEFAULT_CHANNEL) {
      throw GiveUp.INSTANCE;
    }
    return t;
  }
}
