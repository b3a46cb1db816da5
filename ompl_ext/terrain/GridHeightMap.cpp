#include "ompl_ext/terrain/GridHeightMap.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ompl_ext::terrain
{
    namespace
    {
        /** Catmull-Rom weights of the four samples around t ∈ [0, 1), and their derivatives. */
        void catmullRom(double t, double w[4], double dw[4])
        {
            const double t2 = t * t, t3 = t2 * t;
            w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
            w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
            w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
            w[3] = 0.5 * (t3 - t2);
            dw[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
            dw[1] = 0.5 * (9.0 * t2 - 10.0 * t);
            dw[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
            dw[3] = 0.5 * (3.0 * t2 - 2.0 * t);
        }

        std::runtime_error loadError(const std::string &file, const std::string &problem)
        {
            return std::runtime_error("height map " + file + ": " + problem);
        }

        std::vector<double> readCsv(const std::string &file, int &rows, int &cols)
        {
            std::ifstream in(file);
            std::vector<double> values;
            rows = cols = 0;
            int lineNumber = 0;
            for (std::string line; std::getline(in, line);)
            {
                ++lineNumber;
                if (line.find_first_not_of(" \t\r") == std::string::npos)
                    continue;
                std::stringstream cells(line);
                int count = 0;
                for (std::string cell; std::getline(cells, cell, ',');)
                {
                    char *end = nullptr;
                    const double value = std::strtod(cell.c_str(), &end);
                    if (end == cell.c_str() || std::string(end).find_first_not_of(" \t\r") != std::string::npos)
                        throw loadError(file,
                                        "line " + std::to_string(lineNumber) + ": '" + cell + "' is not a number");
                    if (!std::isfinite(value))
                        throw loadError(file, "line " + std::to_string(lineNumber) + ": value " +
                                                  std::to_string(count + 1) + " is not finite");
                    values.push_back(value);
                    ++count;
                }
                if (rows > 0 && count != cols)
                    throw loadError(file, "line " + std::to_string(lineNumber) + " has " + std::to_string(count) +
                                              " values, the first row has " + std::to_string(cols));
                cols = count;
                ++rows;
            }
            return values;
        }

        std::vector<double> readPgm(const std::string &file, int &rows, int &cols)
        {
            std::ifstream in(file, std::ios::binary);
            std::string magic;
            in >> magic;
            if (magic != "P5" && magic != "P2")
                throw loadError(file, "not a PGM file (magic '" + magic + "', expected P5 or P2)");
            long header[3] = {0, 0, 0};  // width, height, maxval
            for (long &value : header)
            {
                in >> std::ws;
                while (in.peek() == '#')
                {
                    std::string comment;
                    std::getline(in, comment);
                    in >> std::ws;
                }
                if (!(in >> value) || value <= 0)
                    throw loadError(file, "malformed PGM header (width, height, maxval must be positive integers)");
            }
            if (header[2] > 65535)
                throw loadError(file, "PGM maxval " + std::to_string(header[2]) + " exceeds 65535");
            // The pixels must fit in what is left of the file (a byte or two each in P5, at least a digit and a
            // separator in P2): checked before anything is allocated for them.
            const std::streamoff headerEnd = in.tellg();
            in.seekg(0, std::ios::end);
            const auto remaining = static_cast<unsigned long long>(std::max<std::streamoff>(in.tellg() - headerEnd, 0));
            in.seekg(headerEnd);
            const unsigned long long minimumBytes = magic == "P5" ? (header[2] < 256 ? 1ull : 2ull) : 1ull;
            if (header[0] > 1000000 || header[1] > 1000000 ||
                static_cast<unsigned long long>(header[0]) * static_cast<unsigned long long>(header[1]) * minimumBytes >
                    remaining + 1)
                throw loadError(file, "the header's " + std::to_string(header[0]) + " x " + std::to_string(header[1]) +
                                          " pixels do not fit in the file's " + std::to_string(remaining) +
                                          " bytes of pixel data");
            cols = static_cast<int>(header[0]);
            rows = static_cast<int>(header[1]);
            const std::size_t count = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
            std::vector<double> values;
            values.reserve(count);
            if (magic == "P2")
            {
                for (long v; values.size() < count && in >> v;)
                    values.push_back(static_cast<double>(v));
            }
            else
            {
                in.get();  // the single whitespace after maxval
                const int bytes = header[2] < 256 ? 1 : 2;
                std::vector<unsigned char> data(count * bytes);
                in.read(reinterpret_cast<char *>(data.data()), static_cast<std::streamsize>(data.size()));
                if (static_cast<std::size_t>(in.gcount()) != data.size())
                    throw loadError(file, "expected " + std::to_string(data.size()) + " bytes of pixels for " +
                                              std::to_string(cols) + " x " + std::to_string(rows) + ", found " +
                                              std::to_string(in.gcount()));
                for (std::size_t i = 0; i < count; ++i)
                    values.push_back(bytes == 1 ? data[i] : 256.0 * data[2 * i] + data[2 * i + 1]);  // big-endian
            }
            if (values.size() != count)
                throw loadError(file, "expected " + std::to_string(count) + " pixels, found " +
                                          std::to_string(values.size()));
            return values;
        }
    }  // namespace

    GridHeightMap::GridHeightMap(std::vector<double> heights, int rows, int cols, double metresPerPixel,
                                 Eigen::Vector2d origin)
      : HeightField(origin, origin + Eigen::Vector2d(std::max(cols - 1, 1), std::max(rows - 1, 1)) *
                                         (metresPerPixel > 0.0 && std::isfinite(metresPerPixel) ? metresPerPixel : 1.0))
      , heights_(std::move(heights))
      , rows_(rows)
      , cols_(cols)
      , metresPerPixel_(metresPerPixel)
      , origin_(std::move(origin))
    {
        if (!(metresPerPixel > 0.0) || !std::isfinite(metresPerPixel))
            throw std::invalid_argument("GridHeightMap: metres per pixel must be finite and > 0");
        if (rows < 4 || cols < 4)
            throw std::invalid_argument("GridHeightMap: the grid must be at least 4 x 4 samples, got " +
                                        std::to_string(rows) + " x " + std::to_string(cols));
        if (heights_.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
            throw std::invalid_argument("GridHeightMap: " + std::to_string(heights_.size()) + " values for a " +
                                        std::to_string(rows) + " x " + std::to_string(cols) + " grid");
        const auto bad = std::find_if(heights_.begin(), heights_.end(), [](double h) { return !std::isfinite(h); });
        if (bad != heights_.end())
        {
            const long index = bad - heights_.begin();
            throw std::invalid_argument("GridHeightMap: height at row " + std::to_string(index / cols) + ", column " +
                                        std::to_string(index % cols) + " is not finite");
        }
        // The slope bound: the largest gradient on a grid 4x finer than the samples, with a 25% margin for the
        // spline between those points.
        for (int i = 0; i <= 4 * (rows - 1); ++i)
            for (int j = 0; j <= 4 * (cols - 1); ++j)
                maxSlope_ =
                    std::max(maxSlope_, gradient(origin_ + Eigen::Vector2d(j, i) * (0.25 * metresPerPixel_)).norm());
        maxSlope_ *= 1.25;
    }

    GridHeightMapPtr GridHeightMap::load(const std::string &file, double metresPerPixel, double heightScale,
                                         Eigen::Vector2d origin)
    {
        if (!std::ifstream(file))
            throw loadError(file, "cannot be opened");
        if (!(heightScale > 0.0) || !std::isfinite(heightScale))
            throw loadError(file, "height scale must be finite and > 0");
        int rows = 0, cols = 0;
        const std::string extension = file.size() >= 4 ? file.substr(file.size() - 4) : "";
        std::vector<double> values;
        if (extension == ".csv")
            values = readCsv(file, rows, cols);
        else if (extension == ".pgm")
            values = readPgm(file, rows, cols);
        else
            throw loadError(file, "unknown format (expected .csv or .pgm)");
        for (double &v : values)
            v *= heightScale;
        try
        {
            return std::make_shared<GridHeightMap>(std::move(values), rows, cols, metresPerPixel, std::move(origin));
        }
        catch (const std::invalid_argument &e)
        {
            throw loadError(file, e.what());
        }
    }

    double GridHeightMap::sample(int row, int col) const
    {
        row = std::clamp(row, 0, rows_ - 1);
        col = std::clamp(col, 0, cols_ - 1);
        return heights_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
                        static_cast<std::size_t>(col)];
    }

    double GridHeightMap::evaluate(const Eigen::Vector2d &p, Eigen::Vector2d *gradient) const
    {
        const double u = std::clamp((p.x() - origin_.x()) / metresPerPixel_, 0.0, cols_ - 1.0);
        const double v = std::clamp((p.y() - origin_.y()) / metresPerPixel_, 0.0, rows_ - 1.0);
        const int j = std::min(static_cast<int>(u), cols_ - 2), i = std::min(static_cast<int>(v), rows_ - 2);
        double wu[4], dwu[4], wv[4], dwv[4];
        catmullRom(u - j, wu, dwu);
        catmullRom(v - i, wv, dwv);
        double h = 0.0, hu = 0.0, hv = 0.0;
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
            {
                const double s = sample(i - 1 + a, j - 1 + b);
                h += wv[a] * wu[b] * s;
                hu += wv[a] * dwu[b] * s;
                hv += dwv[a] * wu[b] * s;
            }
        if (gradient != nullptr)
            *gradient = Eigen::Vector2d(hu, hv) / metresPerPixel_;
        return h;
    }

    double GridHeightMap::height(const Eigen::Vector2d &p) const
    {
        return evaluate(p, nullptr);
    }

    Eigen::Vector2d GridHeightMap::gradient(const Eigen::Vector2d &p) const
    {
        Eigen::Vector2d g;
        evaluate(p, &g);
        return g;
    }

    double GridHeightMap::maxSlope() const
    {
        return maxSlope_;
    }

    double GridHeightMap::featureLength() const
    {
        return metresPerPixel_;
    }
}  // namespace ompl_ext::terrain
