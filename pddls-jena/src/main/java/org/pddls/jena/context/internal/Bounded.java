package org.pddls.jena.context.internal;

import java.io.IOException;
import java.io.InputStream;

/** Reads a stream up to a size cap, so a huge or endless context document costs bounded memory. */
public final class Bounded {

  private Bounded() {}

  public static byte[] read(InputStream in, long maxBytes) throws IOException {
    byte[] bytes = in.readNBytes((int) Math.min(Integer.MAX_VALUE - 8, maxBytes + 1));
    if (bytes.length > maxBytes) {
      throw new IOException("document larger than the size cap of " + maxBytes + " bytes");
    }
    return bytes;
  }
}
