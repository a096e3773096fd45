#include "io/output_schema.h"

namespace atb::io {

const std::vector<OutputField<PointOutput>>& getPointOutputFields() {
    using P = PointOutput;
    using K = OutputField<P>::Kind;
    static const std::vector<OutputField<P>> fields{
        {"name", K::Name, true, &P::name},
        {"segment", K::SimulatedSegment, true, &P::segment},
        {"point", K::Point, true, &P::p_S_m},
        {"relative_to", K::Reference, false, &P::relative_to},
    };
    return fields;
}

const std::vector<OutputField<AccelerometerOutput>>& getAccelerometerFields() {
    using A = AccelerometerOutput;
    using K = OutputField<A>::Kind;
    static const std::vector<OutputField<A>> fields{
        {"name", K::Name, true, &A::name},
        {"segment", K::SimulatedSegment, true, &A::segment},
        {"point", K::Point, true, &A::p_S_m},
        {"subtract_gravity", K::Flag, false, &A::subtract_gravity},
        {"axes", K::Reference, false, &A::axes},
    };
    return fields;
}

const std::vector<OutputField<SegmentAngleOutput>>& getSegmentAngleFields() {
    using A = SegmentAngleOutput;
    using K = OutputField<A>::Kind;
    static const std::vector<OutputField<A>> fields{
        {"name", K::Name, true, &A::name},
        {"segments", K::SegmentPair, true,
         std::array<std::string A::*, 2>{&A::segment_a, &A::segment_b}},
        {"axis", K::Axis, false, &A::axis},
        {"included", K::Flag, false, &A::included},
    };
    return fields;
}

const std::vector<OutputField<AngularOutput>>& getAngularOutputFields() {
    using A = AngularOutput;
    using K = OutputField<A>::Kind;
    static const std::vector<OutputField<A>> fields{
        {"segment", K::SimulatedSegment, true, &A::segment},
        {"relative_to", K::Reference, false, &A::relative_to},
    };
    return fields;
}

const std::vector<OutputField<JointLoadOutput>>& getJointLoadOutputFields() {
    using J = JointLoadOutput;
    using K = OutputField<J>::Kind;
    static const std::vector<OutputField<J>> fields{
        {"joint", K::SimulatedJoint, true, &J::joint},
        {"axes", K::Reference, false, &J::axes},
    };
    return fields;
}

const std::vector<OutputField<SumOutput>>& getSumFields() {
    using S = SumOutput;
    using K = OutputField<S>::Kind;
    static const std::vector<OutputField<S>> fields{
        {"name", K::Name, true, &S::name},
        {"columns", K::Columns, true, &S::columns},
    };
    return fields;
}

}  // namespace atb::io
