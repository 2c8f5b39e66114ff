package org.pddls.jena.json;

import jakarta.json.JsonObject;
import jakarta.json.JsonValue;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.Reader;
import java.io.StringReader;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.json.internal.JsonDecoder;
import org.pddls.jena.json.internal.JsonEncoder;
import org.pddls.jena.json.internal.LocatedJson;

/**
 * PDDL-JSON: the whole model as JSON, formulas structured (see {@code pddl-json.schema.json} beside this
 * class and {@code pddls-jena/README.md}). {@code decode(encode(m))} equals {@code m} for every model.
 * Thread-safe; all methods are pure functions of their arguments.
 */
public final class PddlJson {
  /** The class path location of the JSON Schema (draft 2020-12) of PDDL-JSON. */
  public static final String SCHEMA_RESOURCE = "/org/pddls/jena/json/pddl-json.schema.json";

  private final PddlJsonSettings settings;

  private PddlJson(PddlJsonSettings settings) {
    this.settings = settings;
  }

  public static PddlJson create() {
    return new PddlJson(PddlJsonSettings.DEFAULT);
  }

  public static PddlJson create(PddlJsonSettings settings) {
    return new PddlJson(settings);
  }

  /** The document as a PDDL-JSON object. */
  public JsonObject encode(PddlDocument document) {
    return JsonEncoder.encode(document);
  }

  /** A JSON tree (without positions) as a model; every error goes to the handler, then it throws. */
  public PddlDocument decode(JsonValue json, String sourceName, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    PddlDocument d = JsonDecoder.decode(json, sourceName, collector);
    return finish(d, collector, sourceName);
  }

  /** Parses JSON text; diagnostics carry its line and column. */
  public PddlDocument read(Reader in, String sourceName, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    LocatedJson.Result json = LocatedJson.read(in, sourceName, settings.maxNestingDepth(), collector);
    PddlDocument d = json == null ? null : JsonDecoder.decode(json, sourceName, collector);
    return finish(d, collector, sourceName);
  }

  public PddlDocument read(String text, String sourceName, ErrorHandler handler) {
    return read(new StringReader(text), sourceName, handler);
  }

  /** Reads a file (strict UTF-8). */
  public PddlDocument read(Path file, ErrorHandler handler) {
    return read(readUtf8(file, handler, settings.maxErrors()), file.toString(), handler);
  }

  public String toJson(PddlDocument document) {
    return toText(encode(document), settings.pretty());
  }

  public void write(PddlDocument document, OutputStream out) {
    writeText(toJson(document), out);
  }

  // ---- shared by the JSON-LD format

  /** JSON text of a value ({@link JsonWriter}), one member a line or all on one line, ending in a newline. */
  public static String toText(JsonValue value, boolean pretty) {
    return JsonWriter.toText(value, pretty, 4);
  }

  public static void writeText(String text, OutputStream out) {
    try {
      Writer w = new java.io.OutputStreamWriter(out, StandardCharsets.UTF_8);
      w.write(text);
      w.flush();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** A file's text, decoded as strict UTF-8; an unreadable or non-UTF-8 file is a located error. */
  public static String readUtf8(Path file, ErrorHandler handler, int maxErrors) {
    DiagnosticCollector collector = new DiagnosticCollector(handler, maxErrors, PddlJsonException::new);
    try (InputStream in = Files.newInputStream(file)) {
      return StandardCharsets.UTF_8.newDecoder()
          .onMalformedInput(CodingErrorAction.REPORT)
          .onUnmappableCharacter(CodingErrorAction.REPORT)
          .decode(java.nio.ByteBuffer.wrap(in.readAllBytes()))
          .toString();
    } catch (CharacterCodingException e) {
      collector.report(Diagnostic.fatal(SourceSpan.at(file.toString(), 0, 0), "bad-encoding",
          "the file is not UTF-8", "save it as UTF-8"));
    } catch (IOException e) {
      collector.report(Diagnostic.fatal(SourceSpan.at(file.toString(), 0, 0), "cannot-read",
          "cannot read the file: " + e.getMessage(), "check the path and permissions"));
    }
    throw new IllegalStateException("unreachable: a fatal diagnostic throws");
  }

  private DiagnosticCollector collector(ErrorHandler handler) {
    return new DiagnosticCollector(handler, settings.maxErrors(), PddlJsonException::new);
  }

  private static PddlDocument finish(PddlDocument d, DiagnosticCollector collector, String sourceName) {
    collector.throwIfErrors();
    if (d == null) {
      collector.report(Diagnostic.fatal(SourceSpan.at(sourceName, 0, 0), "json-no-document",
          "no PDDL-JSON document in the input", "write a pddl:Domain or pddl:Problem object"));
    }
    return d;
  }
}
