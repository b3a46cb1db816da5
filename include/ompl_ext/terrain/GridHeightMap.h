#ifndef OMPL_EXT_TERRAIN_GRID_HEIGHT_MAP_
#define OMPL_EXT_TERRAIN_GRID_HEIGHT_MAP_

#include "ompl_ext/terrain/HeightField.h"

#include <string>
#include <vector>

namespace ompl_ext::terrain
{
    OMPL_CLASS_FORWARD(GridHeightMap);

    /** \brief A height map sampled on a regular grid, interpolated by Catmull-Rom bicubic splines, so h and ∇h
        are continuous (C¹). Sample (i, j) (row i, column j) sits at origin + (j, i) · metresPerPixel; the
        rectangle spans the samples. Heights at the border are extended by clamping. */
    class GridHeightMap : public HeightField
    {
    public:
        /** \e heights has rows × cols values, row-major. Throws std::invalid_argument if the grid is smaller than
            4 × 4, has the wrong number of values, a non-finite value, or metresPerPixel <= 0. */
        GridHeightMap(std::vector<double> heights, int rows, int cols, double metresPerPixel,
                      Eigen::Vector2d origin = Eigen::Vector2d::Zero());

        /** \brief Load a height map: a .csv file (one row of comma-separated heights per line) or a binary
            or ASCII PGM (P5/P2, 8 or 16 bit). Height = value × heightScale. Throws std::runtime_error naming
            the file and the problem (missing, malformed, rows of different lengths, NaN, too small). */
        static GridHeightMapPtr load(const std::string &file, double metresPerPixel, double heightScale,
                                     Eigen::Vector2d origin = Eigen::Vector2d::Zero());

        double height(const Eigen::Vector2d &p) const override;
        Eigen::Vector2d gradient(const Eigen::Vector2d &p) const override;
        double maxSlope() const override;
        double featureLength() const override;

        /** \brief Rows of the grid of heights. */
        int rows() const
        {
            return rows_;
        }
        /** \brief Columns of the grid of heights (values per row). */
        int cols() const
        {
            return cols_;
        }

    private:
        double sample(int row, int col) const;
        /** h and ∇h together. */
        double evaluate(const Eigen::Vector2d &p, Eigen::Vector2d *gradient) const;

        std::vector<double> heights_;
        int rows_, cols_;
        double metresPerPixel_;
        Eigen::Vector2d origin_;
        double maxSlope_{0.0};
    };
}  // namespace ompl_ext::terrain

#endif
