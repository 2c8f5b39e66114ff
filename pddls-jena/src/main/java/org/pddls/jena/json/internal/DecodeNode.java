package org.pddls.jena.json.internal;

import java.math.BigDecimal;
import java.util.List;
import org.pddls.core.model.SourceSpan;

/**
 * One value of a document being decoded into the model, as {@link ModelDecoder} sees it: a PDDL-JSON value
 * or an RDF node. Members are asked for by their PDDL-JSON key (the RDF property is the key's IRI); every
 * shape error is reported by the node, with the format's own code prefix ({@code json-} or {@code rdf-}),
 * phrasing and position, so the decoder states each construct once and each format keeps its diagnostics.
 */
public interface DecodeNode {
  /** Where this value is, for the model's spans and the diagnostics. */
  SourceSpan span();

  /** This value as a construct with members (a JSON object, an RDF resource), or null after an error. */
  DecodeNode construct(String what);

  /** This value as a declaration of the kind (a pddl:Type, pddl:Constant, ...), or null after an error. */
  DecodeNode declaration(String kind, String what);

  /** This value as a union type (a pddl:Either), or null after an error. */
  DecodeNode either();

  /** Whether the member is written (a JSON key, present even when null; an RDF triple). */
  boolean has(String key);

  /** Whether the member has a value (JSON null counts as absent). */
  boolean present(String key);

  /** The member's value, or null when absent. */
  DecodeNode member(String key);

  /** The items of the list the member holds; absent means empty. */
  List<DecodeNode> items(String key);

  /** The member as plain text, or null (reported when required or of the wrong shape). */
  String string(String key, boolean required);

  /** The member's text checked as one token of the kind, or null (reported when required or bad). */
  String token(String key, boolean required, Tokens.Kind kind);

  /** The PDDL name the member gives (a JSON string, an RDF symbol's pddl:name), or null after an error. */
  String name(String key, boolean required);

  /** The member's list of texts, each checked as a token of the kind; bad items are reported and left out. */
  List<String> tokens(String key, Tokens.Kind kind);

  /** The member's list of PDDL names; bad items are reported and left out. */
  List<String> names(String key);

  /** Whether this value stands for a symbol by itself (a JSON string, an RDF IRI). */
  boolean isSymbol();

  /** The PDDL name of this symbol value, or null after an error. */
  String symbol();

  /** Whether this value is a number literal. */
  boolean isNumber();

  /** The number this literal value holds, or null after an error. */
  BigDecimal number();

  /** The member as a decimal number, or null (absent, or reported). */
  BigDecimal decimal(String key);

  /** The member's list of decimal numbers; bad items are reported and left out. */
  List<BigDecimal> decimals(String key);

  /** The member as an integer, or null (absent, or reported). */
  Integer integer(String key);

  /** The construct's kind, or null when it states none. */
  String kind();

  /** The construct's kind, or null after reporting that it states none. */
  String requiredKind();

  /** Reports a stated kind other than the one expected here (formats that type every node need not). */
  void expectKind(String kind);

  /** Reports that the kind (when not null) is not one of what may stand here. */
  void unknownKind(String kind, String what, String expected);

  /** Reports a member whose text is not one of its allowed words. */
  void badValue(String key, String value);

  /** Reports a value that decoded to an expression of the wrong sort for where it stands. */
  void misplaced(Misplaced where, String key);

  /** Reports the members nobody read, where the format forbids extra members. */
  void finish();

  /** Where an expression of the wrong sort was found. */
  enum Misplaced {
    /** An argument of an atom or function term that is a number. */
    ARGUMENT,
    /** The target of a fluent update or assignment that is not a function term. */
    TARGET,
    /** An operand of arithmetic or a metric that is not numeric. */
    OPERAND
  }
}
