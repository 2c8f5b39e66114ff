package org.pddls.core.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.ServiceLoader;

/** Looks up the {@link DocumentFormat}s on the class path, by name or by file extension. */
public final class DocumentFormats {

  private final List<DocumentFormat> formats;

  private DocumentFormats(List<DocumentFormat> formats) {
    this.formats = List.copyOf(formats);
  }

  /** The formats registered with {@link ServiceLoader} for the given class loader's class path. */
  public static DocumentFormats load(ClassLoader loader) {
    List<DocumentFormat> found = new ArrayList<>();
    ServiceLoader.load(DocumentFormat.class, loader).forEach(found::add);
    return new DocumentFormats(found);
  }

  public static DocumentFormats load() {
    return load(DocumentFormats.class.getClassLoader());
  }

  public List<DocumentFormat> all() {
    return formats;
  }

  public Optional<DocumentFormat> byName(String name) {
    String key = name.toLowerCase(Locale.ROOT);
    return formats.stream().filter(f -> f.name().equals(key)).findFirst();
  }

  /** The readable format whose extension ends the file name (longest extension wins). */
  public Optional<DocumentFormat> forFile(Path file) {
    String fileName = file.getFileName().toString().toLowerCase(Locale.ROOT);
    DocumentFormat best = null;
    int bestLength = -1;
    for (DocumentFormat f : formats) {
      if (!f.canRead()) {
        continue;
      }
      for (String ext : f.fileExtensions()) {
        if (fileName.endsWith(ext) && ext.length() > bestLength) {
          best = f;
          bestLength = ext.length();
        }
      }
    }
    return Optional.ofNullable(best);
  }
}
