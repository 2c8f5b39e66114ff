package org.pddls.jena.context;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.HashSet;
import java.util.Set;
import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilder;
import javax.xml.parsers.DocumentBuilderFactory;
import javax.xml.parsers.ParserConfigurationException;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.internal.Bounded;
import org.pddls.jena.context.internal.Iris;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.helpers.DefaultHandler;

/**
 * An OASIS XML catalog ({@code catalog-v001.xml}, the format Protégé and the OWL API use for imports) read
 * for its {@code <uri name="IRI" uri="file"/>} and {@code <rewriteURI uriStartString="IRI-prefix"
 * rewritePrefix="folder/"/>} entries. Targets are local files, relative to the catalog's folder. The parser
 * refuses DOCTYPEs, so no entity or DTD is ever resolved (no XXE), and reports into the exception only (the
 * XML parser's default handler would print {@code [Fatal Error]} lines on stderr).
 *
 * <p>The catalog vouches for the files in its own folder only: a target given as a {@code file:} IRI, or
 * one that leads out of the folder ({@code ../x}, an absolute path, a symbolic link), is read only where a
 * {@code file:} IRI would be, under an allowed folder ({@link #vouchesFor}).
 */
public final class Catalog {

  private static final Catalog EMPTY = new Catalog(Map.of(), Map.of(), null, Set.of());

  private final Map<String, Path> exact;
  private final Map<String, Path> rewrites;
  /** The catalog's folder, or null for the empty catalog. */
  private final Path folder;
  /** Targets (files, or rewrite folders) written as file: IRIs. */
  private final Set<Path> fileIriTargets;

  private Catalog(Map<String, Path> exact, Map<String, Path> rewrites, Path folder, Set<Path> fileIriTargets) {
    this.exact = exact;
    this.rewrites = rewrites;
    this.folder = folder;
    this.fileIriTargets = fileIriTargets;
  }

  /** A catalog is a small file; anything much larger is not one. */
  private static final long MAX_BYTES = 16L << 20;

  public static Catalog empty() {
    return EMPTY;
  }

  public static Catalog read(Path file) {
    SourceSpan where = SourceSpan.at(file.toString(), 0, 0);
    Path folder = file.toAbsolutePath().normalize().getParent();
    org.w3c.dom.Document xml;
    if (Files.exists(file) && !Files.isRegularFile(file)) {
      throw new ContextException(Diagnostic.error(where, "catalog-unreadable",
          "the context catalog is not a regular file (a device, a FIFO or a socket)", "give a catalog-v001.xml file"));
    }
    try (var in = Files.newInputStream(file)) {
      xml = secureBuilder().parse(new java.io.ByteArrayInputStream(Bounded.read(in, MAX_BYTES)));
    } catch (SAXParseException e) {
      throw new ContextException(
          Diagnostic.error(
              e.getLineNumber() > 0 ? SourceSpan.at(file.toString(), e.getLineNumber(), Math.max(1, e.getColumnNumber())) : where,
              "catalog-unreadable",
              "cannot read the context catalog: " + e.getMessage(),
              "give an OASIS XML catalog (catalog-v001.xml) without DOCTYPE"));
    } catch (IOException | SAXException | ParserConfigurationException e) {
      throw new ContextException(
          Diagnostic.error(
              where,
              "catalog-unreadable",
              "cannot read the context catalog: " + e.getMessage(),
              "give an OASIS XML catalog (catalog-v001.xml) without DOCTYPE"));
    }
    Map<String, Path> exact = new LinkedHashMap<>();
    Map<String, Path> rewrites = new LinkedHashMap<>();
    Set<Path> fileIris = new HashSet<>();
    List<Diagnostic> problems = new ArrayList<>();
    collect(xml.getElementsByTagNameNS("*", "uri"), "name", "uri", folder, exact, fileIris, problems, where);
    collect(
        xml.getElementsByTagNameNS("*", "rewriteURI"),
        "uriStartString",
        "rewritePrefix",
        folder,
        rewrites,
        fileIris,
        problems,
        where);
    if (!problems.isEmpty()) {
      throw new ContextException(problems);
    }
    return new Catalog(Map.copyOf(exact), Map.copyOf(rewrites), folder, Set.copyOf(fileIris));
  }

  /**
   * Whether the catalog alone allows reading {@code target} (a result of {@link #lookup}): it was written
   * as a name relative to the catalog and, symbolic links followed, lies in the catalog's folder.
   */
  public boolean vouchesFor(Path target) {
    if (folder == null || fileIriTargets.stream().anyMatch(target::startsWith)) {
      return false;
    }
    try {
      return target.toRealPath().startsWith(folder.toRealPath());
    } catch (IOException e) {
      return target.normalize().startsWith(folder);
    }
  }

  /** The local file for an IRI: an exact entry, else the longest matching rewrite. */
  public Optional<Path> lookup(String iri) {
    Path p = exact.get(iri);
    if (p != null) {
      return Optional.of(p);
    }
    String best = null;
    for (String prefix : rewrites.keySet()) {
      if (iri.startsWith(prefix) && (best == null || prefix.length() > best.length())) {
        best = prefix;
      }
    }
    if (best == null) {
      return Optional.empty();
    }
    Path folder = rewrites.get(best);
    Path target = folder.resolve(iri.substring(best.length())).normalize();
    return target.startsWith(folder) ? Optional.of(target) : Optional.empty();
  }

  private static void collect(
      NodeList nodes,
      String keyAttr,
      String targetAttr,
      Path folder,
      Map<String, Path> into,
      Set<Path> fileIris,
      List<Diagnostic> problems,
      SourceSpan where) {
    for (int i = 0; i < nodes.getLength(); i++) {
      Element e = (Element) nodes.item(i);
      String key = e.getAttribute(keyAttr);
      String target = e.getAttribute(targetAttr);
      Path path = localTarget(target, folder);
      if (key.isEmpty() || path == null) {
        problems.add(
            Diagnostic.error(
                where,
                "catalog-entry",
                "catalog entry <" + e.getLocalName() + " " + keyAttr + "=\"" + key + "\" " + targetAttr
                    + "=\"" + target + "\"> is not a mapping to a local file",
                "catalog targets are file names relative to the catalog or file: IRIs"));
      } else {
        into.put(key, path);
        if (Iris.hasScheme(target)) {
          fileIris.add(path);
        }
      }
    }
  }

  private static Path localTarget(String target, Path folder) {
    if (target.isEmpty()) {
      return null;
    }
    try {
      if (Iris.hasScheme(target)) {
        URI uri = URI.create(target);
        return "file".equalsIgnoreCase(uri.getScheme()) ? Path.of(uri).normalize() : null;
      }
      return folder.resolve(target).normalize();
    } catch (IllegalArgumentException e) {
      return null;
    }
  }

  private static DocumentBuilder secureBuilder() throws ParserConfigurationException {
    DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
    f.setNamespaceAware(true);
    f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
    f.setFeature("http://xml.org/sax/features/external-general-entities", false);
    f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
    f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
    f.setAttribute(XMLConstants.ACCESS_EXTERNAL_DTD, "");
    f.setAttribute(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
    f.setXIncludeAware(false);
    f.setExpandEntityReferences(false);
    DocumentBuilder builder = f.newDocumentBuilder();
    builder.setErrorHandler(new DefaultHandler() {
      @Override
      public void warning(SAXParseException e) {}

      @Override
      public void error(SAXParseException e) throws SAXException {
        throw e;
      }

      @Override
      public void fatalError(SAXParseException e) throws SAXException {
        throw e;
      }
    });
    return builder;
  }
}
