// SPDX-License-Identifier: GPL-3.0-or-later
// The one-page images (a recording's report, a study's overview) share their page: its
// size, ink, fonts and section titles, so that they read as one family.
#pragma once

#include <QBuffer>
#include <QColor>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <QRect>
#include <QString>

#include <string>
#include <string_view>

#include "accelcal/error.h"
#include "accelcal/output_file.h"

namespace accelcal::ui::page {

inline constexpr int kWidth = 1600, kHeight = 1200, kMargin = 32;
inline const QColor kInk(34, 34, 34), kMuted(105, 105, 105), kGrid(228, 228, 228);

/// DejaVu Sans (fonts-dejavu-core) at a pixel size: the same on every machine.
inline QFont font(int pixels, bool bold = false) {
    QFont f("DejaVu Sans");
    f.setPixelSize(pixels);
    f.setBold(bold);
    return f;
}

/// A section's title at the top left of its area.
inline void title(QPainter& p, const QRect& area, const QString& text) {
    p.setFont(font(16, true));
    p.setPen(kInk);
    p.drawText(area.left(), area.top() + 16, text);
}

/// The page as PNG at path, written atomically (its text chunks too). Throws Error
/// naming path.
inline void writePng(const QImage& image, const std::string& path) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) throw Error(path, "", "the page could not be encoded as PNG");
    writeFileAtomically(
        path, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace accelcal::ui::page
