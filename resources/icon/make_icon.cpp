// SPDX-License-Identifier: GPL-3.0-or-later
// Draws accelcal's icon (the unit sphere with its axes and still points, some off the
// sphere before calibration) as PNG at the sizes the desktop asks for. Run at build time,
// so the repository holds the recipe, not the pixels.
//
//   accelcal-make-icon SIZE OUT.png
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QRadialGradient>

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: accelcal-make-icon SIZE OUT.png\n");
        return 2;
    }
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    const int size = std::atoi(argv[1]);
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 256.0, size / 256.0);
    // A rounded tile, then the sphere.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(28, 52, 84));
    p.drawRoundedRect(QRectF(8, 8, 240, 240), 44, 44);
    QRadialGradient shade(QPointF(104, 100), 120);
    shade.setColorAt(0, QColor(236, 240, 246));
    shade.setColorAt(1, QColor(150, 166, 188));
    p.setBrush(shade);
    p.drawEllipse(QPointF(128, 128), 86, 86);
    // The equator and a meridian, the axes' colours.
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(31, 119, 180), 5));
    p.drawEllipse(QPointF(128, 128), 86, 28);
    p.setPen(QPen(QColor(44, 160, 44), 5));
    p.drawEllipse(QPointF(128, 128), 30, 86);
    p.setPen(QPen(QColor(214, 39, 40), 5));
    p.drawLine(QPointF(128, 30), QPointF(128, 226));
    // Still points: blue on the sphere, orange off it.
    const double pi = std::acos(-1.0);
    for (int k = 0; k < 7; ++k) {
        const double a = 2 * pi * k / 7 + 0.4;
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(31, 102, 204));
        p.drawEllipse(QPointF(128 + 86 * std::cos(a), 128 + 86 * std::sin(a)), 9, 9);
        p.setBrush(QColor(237, 125, 33));
        p.drawEllipse(QPointF(128 + 104 * std::cos(a + 0.45), 128 + 104 * std::sin(a + 0.45)), 8,
                      8);
    }
    p.end();
    return image.save(QString::fromLocal8Bit(argv[2])) ? 0 : 1;
}
